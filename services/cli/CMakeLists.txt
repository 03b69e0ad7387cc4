# SPDX-License-Identifier: Apache-2.0
# igmpc: the command-line front end (build/bin/igmpc). Each subcommand is one file that registers
# itself with the SubcommandRegistry; list new command files here.
add_executable(igmpc
  bench_command.cc
  experiment_command.cc
  main.cc
  progress_line.cc
  report_command.cc
  run_command.cc
  scenario_command.cc
  subcommand_registry.cc
)
target_include_directories(igmpc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(igmpc PRIVATE igmpc::core igmpc_experiments igmpc::bench igmpc::scenario
                      igmpc::report igmpc::logging CLI11::CLI11 igmpc_build_info igmpc_warnings)
# --refine ipopt needs the refiner layer; without it the flag fails with a clear error.
if(TARGET igmpc::refine AND
   EXISTS ${PROJECT_SOURCE_DIR}/common/refine/igmpc/refine/ipopt_geolocation_refiner.h)
  target_link_libraries(igmpc PRIVATE igmpc::refine)
  target_compile_definitions(igmpc PRIVATE IGMPC_HAVE_IPOPT_REFINER=1)
endif()
