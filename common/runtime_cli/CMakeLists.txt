# SPDX-License-Identifier: Apache-2.0
# igmpc::runtime_cli: the command-line flags every runtime process shares (scenario, domain, QoS,
# mode, overrides, --help-faults): only the runtimes' main files use it.
find_package(nlohmann_json 3 REQUIRED)
add_library(igmpc_runtime_cli igmpc/runtime_cli/runtime_flags.cc)
add_library(igmpc::runtime_cli ALIAS igmpc_runtime_cli)
target_include_directories(igmpc_runtime_cli
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(igmpc_runtime_cli
  PUBLIC igmpc::dds igmpc::runtime igmpc::scenario CLI11::CLI11
  PRIVATE igmpc::report igmpc_build_info igmpc_warnings)
