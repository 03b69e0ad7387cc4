# SPDX-License-Identifier: Apache-2.0
# igmpc_node_report: what every runtime process shares at the end of its mission (the common
# part of its JSON report, the final flush); the start of the middleware-free runtime layer
# (docs/architecture.md).
find_package(nlohmann_json 3 REQUIRED)
add_library(igmpc_node_report node_report.cc)
target_link_libraries(igmpc_node_report
  PUBLIC igmpc::dds nlohmann_json::nlohmann_json
  PRIVATE igmpc::report $<BUILD_INTERFACE:igmpc_warnings>)
