# SPDX-License-Identifier: Apache-2.0
# igmpc-coordinator: the fusion centre and central planner of the distributed runtime. The
# logic is in igmpc_coordinator_node (tests run it over the in-process transport).
find_package(nlohmann_json 3 REQUIRED)

add_library(igmpc_coordinator_node coordinator_journal.cc geolocation_coordinator_node.cc)
target_include_directories(igmpc_coordinator_node PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(igmpc_coordinator_node
  PUBLIC igmpc::dds igmpc::runtime igmpc::core
  PRIVATE igmpc::report nlohmann_json::nlohmann_json $<BUILD_INTERFACE:igmpc_warnings>)

add_executable(igmpc-coordinator main.cc)
target_link_libraries(igmpc-coordinator PRIVATE igmpc_coordinator_node igmpc::runtime_cli
                      igmpc::scenario igmpc_warnings)
if(TARGET igmpc::refine AND
   EXISTS ${PROJECT_SOURCE_DIR}/common/refine/igmpc/refine/ipopt_geolocation_refiner.h)
  target_link_libraries(igmpc-coordinator PRIVATE igmpc::refine)
  target_compile_definitions(igmpc-coordinator PRIVATE IGMPC_HAVE_IPOPT_REFINER=1)
endif()
