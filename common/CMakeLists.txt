# SPDX-License-Identifier: Apache-2.0
# Layers (each a target; the graph forbids a lower layer from reaching a higher one):
#   igmpc::core      Eigen only: models, sensors, estimators, objectives, constraints, planning,
#                    simulation, in-process missions. No DDS, Ipopt, Protobuf or I/O.
#   igmpc::logging   the one logging header over spdlog.
#   igmpc::scenario  Protobuf scenario files -> core configs; run records -> JSON.
#   igmpc::refine    the Ipopt refiner behind the core's GeolocationRefiner interface.

add_library(igmpc_core
  igmpc/constraints/no_go_zone.cc
  igmpc/estimation/ekf_slam.cc
  igmpc/estimation/geolocation_belief.cc
  igmpc/estimation/information_filter.cc
  igmpc/mission/constraint_audit.cc
  igmpc/mission/geolocation_fusion_centre.cc
  igmpc/mission/geolocation_mission.cc
  igmpc/mission/geolocation_recorder.cc
  igmpc/mission/geolocation_step.cc
  igmpc/mission/mission_record.cc
  igmpc/mission/objective_schedule.cc
  igmpc/mission/splam_mission.cc
  igmpc/mission/splam_robot_step.cc
  igmpc/mission/truth_linearised_covariance.cc
  igmpc/models/uav_model.cc
  igmpc/models/unicycle_model.cc
  igmpc/objectives/objective.cc
  igmpc/planning/coordinate_descent_planner.cc
  igmpc/planning/exhaustive_tree_search.cc
  igmpc/planning/geolocation_planner.cc
  igmpc/planning/geolocation_prediction.cc
  igmpc/planning/geolocation_safe_manoeuvre.cc
  igmpc/planning/geolocation_escape_manoeuvre.cc
  igmpc/planning/plan.cc
  igmpc/planning/plan_refiner.cc
  igmpc/planning/splam_prediction.cc
  igmpc/planning/planner_settings.cc
  igmpc/planning/zone_shift.cc
  igmpc/sensors/bearing_elevation_camera.cc
  igmpc/sensors/range_bearing_sensor.cc
  igmpc/simulation/geolocation_simulator.cc
  igmpc/simulation/splam_simulator.cc
)
add_library(igmpc::core ALIAS igmpc_core)
# Installed targets (cmake/igmpc_install.cmake) name their include folder for the build tree
# only, and take igmpc_warnings as a build-only dependency.
target_include_directories(igmpc_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(igmpc_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:igmpc_warnings>)

if(IGMPC_BUILD_LOGGING)
  add_library(igmpc_logging logging/igmpc/logging.cc)
  add_library(igmpc::logging ALIAS igmpc_logging)
  target_include_directories(igmpc_logging
                             PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/logging>)
  target_link_libraries(igmpc_logging PUBLIC spdlog::spdlog
                        PRIVATE $<BUILD_INTERFACE:igmpc_warnings>)
endif()

#   igmpc::report    SVG figures and the self-contained report.html of a run or experiment.
#   igmpc::dds       the Fast DDS adapter (generated types, conversions, transports).
# Each optional layer is built when its part is on (cmake/igmpc_parts.cmake).
add_subdirectory(igmpc/report)
if(IGMPC_BUILD_SCENARIO)
  add_subdirectory(igmpc/scenario)
  add_subdirectory(igmpc/experiments)
  add_subdirectory(bench)
endif()
if(IGMPC_BUILD_REFINER)
  add_subdirectory(igmpc/refine)
endif()
if(IGMPC_BUILD_RUNTIME)
  add_subdirectory(igmpc/dds)
  add_subdirectory(igmpc/runtime)
endif()
