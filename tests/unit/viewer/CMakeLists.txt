# SPDX-License-Identifier: Apache-2.0
# Unit tests of igmpc::viewer: the view, its JSON, the Foxglove messages, replay, and the view of
# a whole mission run by the runtime nodes over the in-process transport.
if(IGMPC_UNIT_TESTS)
  add_executable(igmpc_viewer_tests
    confidence_ellipse_test.cc
    foxglove_protocol_test.cc
    foxglove_scene_test.cc
    in_process_view_test.cc
    mission_view_test.cc
    run_replay_test.cc
  )
  target_compile_definitions(igmpc_viewer_tests PRIVATE IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(igmpc_viewer_tests PRIVATE igmpc::viewer igmpc::scenario
                        igmpc_simulator_node igmpc_agent_node igmpc_coordinator_node
                        GTest::gtest_main igmpc_warnings)
  gtest_discover_tests(igmpc_viewer_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()
