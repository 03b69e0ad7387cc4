# SPDX-License-Identifier: Apache-2.0
# igmpc::scenario: Protobuf scenario files -> core configs, and run records <-> JSON. The
# generated Protobuf code stays private: the public headers speak only core types. It quotes
# what a file holds with igmpc::report's terminal escaping (report/text_escaping.h).
add_library(igmpc_scenario
  igmpc/scenario/input_file.cc
  igmpc/scenario/run_record_io.cc
  igmpc/scenario/scenario.cc
  igmpc/scenario/scenario_overrides.cc
  igmpc/scenario/shipped_files.cc
  igmpc/scenario/team_scenario.cc
  igmpc/scenario/run_record.proto
  igmpc/scenario/scenario.proto
)
add_library(igmpc::scenario ALIAS igmpc_scenario)

set(IGMPC_SCENARIO_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${IGMPC_SCENARIO_GENERATED_DIR}/igmpc/scenario)
protobuf_generate(TARGET igmpc_scenario LANGUAGE cpp
                  PROTOC_OUT_DIR ${IGMPC_SCENARIO_GENERATED_DIR}
                  OUT_VAR IGMPC_SCENARIO_GENERATED_SOURCES)
# Generated code is not ours to fix: no warnings, and so no -Werror, for it.
set_source_files_properties(${IGMPC_SCENARIO_GENERATED_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")

target_include_directories(igmpc_scenario
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  PRIVATE ${IGMPC_SCENARIO_GENERATED_DIR})
target_link_libraries(igmpc_scenario
  PUBLIC igmpc::core
  PRIVATE protobuf::libprotobuf igmpc::report $<BUILD_INTERFACE:igmpc_warnings>)

# Where shipped_files.cc looks for the scenarios and profiles: beside an installed binary
# (bin/../share/igmpc), and in the source tree for the binaries of a build tree.
include(GNUInstallDirs)
file(RELATIVE_PATH binary_to_data ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/igmpc)
set_source_files_properties(igmpc/scenario/shipped_files.cc PROPERTIES COMPILE_DEFINITIONS
  "IGMPC_BINARY_TO_DATA_DIR=\"${binary_to_data}\";IGMPC_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\"")
