# SPDX-License-Identifier: Apache-2.0
# igmpc-agent: one robot of the distributed runtime. The logic is in igmpc_agent_node (tests run
# it over the in-process transport); main.cc only wires.
find_package(nlohmann_json 3 REQUIRED)

add_library(igmpc_agent_node
  geolocation_agent_node.cc
  splam_agent_node.cc
)
target_include_directories(igmpc_agent_node PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(igmpc_agent_node
  PUBLIC igmpc::dds igmpc::runtime igmpc::core
  PRIVATE igmpc::report nlohmann_json::nlohmann_json $<BUILD_INTERFACE:igmpc_warnings>)

add_executable(igmpc-agent main.cc)
target_link_libraries(igmpc-agent PRIVATE igmpc_agent_node igmpc::runtime_cli igmpc::scenario
                      igmpc_warnings)
