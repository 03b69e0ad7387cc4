# SPDX-License-Identifier: Apache-2.0
if(NOT IGMPC_UNIT_TESTS)
  return()
endif()
add_executable(igmpc_core_tests
  bearing_elevation_camera_test.cc
  constraint_audit_test.cc
  ekf_slam_test.cc
  filter_consistency_test.cc
  geolocation_belief_test.cc
  geolocation_simulator_test.cc
  geolocation_step_test.cc
  information_filter_test.cc
  jacobian_test.cc
  no_go_zone_test.cc
  objective_test.cc
  range_bearing_sensor_test.cc
  splam_simulator_test.cc
  truth_linearised_covariance_test.cc
  uav_model_test.cc
  unicycle_model_test.cc
)
target_link_libraries(igmpc_core_tests PRIVATE igmpc::core GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
