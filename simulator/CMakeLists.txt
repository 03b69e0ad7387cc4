# SPDX-License-Identifier: Apache-2.0
# igmpc-simulator: the ground-truth process of the distributed runtime. The logic is in the
# igmpc_simulator_node library (tests run it over the in-process transport); main.cc only wires.
find_package(nlohmann_json 3 REQUIRED)

add_library(igmpc_simulator_node
  geolocation_simulator_node.cc
  splam_simulator_node.cc
)
target_include_directories(igmpc_simulator_node PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(igmpc_simulator_node
  PUBLIC igmpc::dds igmpc::runtime igmpc::core
  PRIVATE igmpc::report nlohmann_json::nlohmann_json $<BUILD_INTERFACE:igmpc_warnings>)

add_executable(igmpc-simulator main.cc)
target_link_libraries(igmpc-simulator PRIVATE igmpc_simulator_node igmpc::runtime_cli igmpc_warnings)
