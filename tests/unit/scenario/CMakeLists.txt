# SPDX-License-Identifier: Apache-2.0
# igmpc_scenario_tests: scenario files, validation messages, run.json; plus ctest checks of the
# igmpc binary (cli_test.cmake).
if(IGMPC_UNIT_TESTS)
  add_executable(igmpc_scenario_tests
    bad_scenario_corpus_test.cc
    input_file_test.cc
    run_record_io_test.cc
    scenario_overrides_test.cc
    team_scenario_test.cc
    scenario_test.cc
  )
  target_link_libraries(igmpc_scenario_tests PRIVATE igmpc::scenario igmpc::core GTest::gtest_main
                        igmpc_warnings)
  target_compile_definitions(igmpc_scenario_tests PRIVATE
    IGMPC_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    IGMPC_BAD_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad")
  gtest_discover_tests(igmpc_scenario_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

if(TARGET igmpc)
  set(cli_test ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
  set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli_test_runs)
  add_test(NAME IgmpcRun.WritesParsableRunRecordForFiveSteps
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc> -DMODE=run
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/geolocation_paper.textproto
                   -DOUT=${cli_out}/geolocation_paper -P ${cli_test})
  add_test(NAME IgmpcRun.SplamRunWritesParsableRunRecord
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc> -DMODE=splam
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/splam_paper.textproto
                   -DOUT=${cli_out}/splam_paper -P ${cli_test})
  add_test(NAME IgmpcRun.BadScenarioExitsTwoWithOneLineError
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc> -DMODE=bad
                   -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/bad/bank_limit_out_of_range.textproto
                   -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/bad/bank_limit_out_of_range.expected
                   -P ${cli_test})
  add_test(NAME IgmpcRun.TooManyOptionsExitsTwo
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc> -DMODE=options
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/geolocation_paper.textproto
                   -P ${cli_test})
  if(TARGET igmpc::refine)
    add_test(NAME IgmpcRun.RefineIpoptRefinesEveryStep
             COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc> -DMODE=refine
                     -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/geolocation_paper.textproto
                     -DOUT=${cli_out}/geolocation_refine -P ${cli_test})
  endif()
  add_test(NAME IgmpcRun.HelpDocumentsEveryFlag
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc> -DMODE=help -P ${cli_test})
  # What the binaries read, which seeds they take and what their messages echo (issue 23).
  add_test(NAME IgmpcInput.DevicesFifosAndHugeFilesAreRefusedAtOnce
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc>
                   -DSIMULATOR=$<TARGET_FILE:igmpc-simulator> -DMODE=input
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/geolocation_paper.textproto
                   -DOUT=${cli_out}/input -P ${cli_test})
  add_test(NAME IgmpcInput.OutOfRangeSeedsAreRefused
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc>
                   -DSIMULATOR=$<TARGET_FILE:igmpc-simulator> -DMODE=seed
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/geolocation_paper.textproto
                   -DOUT=${cli_out}/seed -P ${cli_test})
  add_test(NAME IgmpcInput.RuntimeBinariesRefuseWhatTheFleetCannotCarry
           COMMAND ${CMAKE_COMMAND} -DSIMULATOR=$<TARGET_FILE:igmpc-simulator> -DMODE=fleet
                   -DBAD_DIR=${CMAKE_CURRENT_SOURCE_DIR}/bad -P ${cli_test})
  add_test(NAME IgmpcInput.MessagesEscapeWhatTheyEcho
           COMMAND ${CMAKE_COMMAND} -DIGMPC=$<TARGET_FILE:igmpc> -DMODE=escape
                   -DOUT=${cli_out}/escape -P ${cli_test})
  get_property(cli_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${cli_tests} PROPERTIES LABELS cli)
endif()
