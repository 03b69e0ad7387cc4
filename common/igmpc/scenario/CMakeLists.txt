# igmpc::scenario: Protobuf scenario files -> core configs, and run records <-> JSON. The
# generated Protobuf code stays private: the public headers speak only core types. It quotes
# what a file holds with igmpc::report's terminal escaping (report/text_escaping.h).
add_library(igmpc_scenario
  input_file.cc
  run_record_io.cc
  scenario.cc
  scenario_overrides.cc
  run_record.proto
  scenario.proto
)
add_library(igmpc::scenario ALIAS igmpc_scenario)

set(IGMPC_SCENARIO_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${IGMPC_SCENARIO_GENERATED_DIR}/igmpc/scenario)
protobuf_generate(TARGET igmpc_scenario LANGUAGE cpp
                  PROTOC_OUT_DIR ${IGMPC_SCENARIO_GENERATED_DIR}/igmpc/scenario
                  OUT_VAR IGMPC_SCENARIO_GENERATED_SOURCES)
# Generated code is not ours to fix: no warnings, and so no -Werror, for it.
set_source_files_properties(${IGMPC_SCENARIO_GENERATED_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")

target_include_directories(igmpc_scenario
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..
  PRIVATE ${IGMPC_SCENARIO_GENERATED_DIR})
target_link_libraries(igmpc_scenario
  PUBLIC igmpc::core
  PRIVATE protobuf::libprotobuf igmpc::report igmpc_warnings)
