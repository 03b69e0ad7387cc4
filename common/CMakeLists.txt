# SPDX-License-Identifier: Apache-2.0
# Layers (each a target; the graph forbids a lower layer from reaching a higher one):
#   igmpc::core      Eigen only: models, sensors, estimators, objectives, constraints, planning,
#                    simulation, in-process missions. No DDS, Ipopt, Protobuf or I/O.
#   igmpc::logging   the one logging header over spdlog.
#   igmpc::scenario  Protobuf scenario files -> core configs; run records -> JSON.
#   igmpc::refine    the Ipopt refiner behind the core's GeolocationRefiner interface.

add_library(igmpc_core
  core/igmpc/constraints/no_go_zone.cc
  core/igmpc/estimation/ekf_slam.cc
  core/igmpc/estimation/geolocation_belief.cc
  core/igmpc/estimation/information_filter.cc
  core/igmpc/mission/constraint_audit.cc
  core/igmpc/mission/geolocation_fusion_centre.cc
  core/igmpc/mission/geolocation_mission.cc
  core/igmpc/mission/geolocation_recorder.cc
  core/igmpc/mission/geolocation_step.cc
  core/igmpc/mission/mission_record.cc
  core/igmpc/mission/objective_schedule.cc
  core/igmpc/mission/splam_mission.cc
  core/igmpc/mission/splam_robot_step.cc
  core/igmpc/mission/truth_linearised_covariance.cc
  core/igmpc/models/uav_model.cc
  core/igmpc/models/unicycle_model.cc
  core/igmpc/objectives/objective.cc
  core/igmpc/planning/coordinate_descent_planner.cc
  core/igmpc/planning/exhaustive_tree_search.cc
  core/igmpc/planning/geolocation_planner.cc
  core/igmpc/planning/geolocation_prediction.cc
  core/igmpc/planning/geolocation_safe_manoeuvre.cc
  core/igmpc/planning/geolocation_escape_manoeuvre.cc
  core/igmpc/planning/plan.cc
  core/igmpc/planning/plan_refiner.cc
  core/igmpc/planning/splam_prediction.cc
  core/igmpc/planning/planner_settings.cc
  core/igmpc/planning/zone_shift.cc
  core/igmpc/sensors/bearing_elevation_camera.cc
  core/igmpc/sensors/range_bearing_sensor.cc
  core/igmpc/simulation/geolocation_simulator.cc
  core/igmpc/simulation/splam_simulator.cc
)
add_library(igmpc::core ALIAS igmpc_core)
# Installed targets (cmake/igmpc_install.cmake) name their include folder for the build tree
# only, and take igmpc_warnings as a build-only dependency.
target_include_directories(igmpc_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core>)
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
#   igmpc::runtime   the middleware-free runtime: samples, the Transport interface and its
#                    in-process implementation, inbox, endpoint, validation, exactly-once ledger,
#                    peers, heartbeats, rejoin, stop signal, step mode, journals, node reports.
#   igmpc::dds       the Fast DDS adapter (generated types, conversions, the Fast DDS transport).
#   igmpc::runtime_cli  the command-line flags every runtime process shares.
#   igmpc::viewer    the mission as a read-only observer sees it: view, replay, JSON, Foxglove.
# Each folder common/NAME holds one target whose headers are common/NAME/igmpc/...; a target
# exports only its own folder, so a file sees only the headers of the targets it links.
# Each optional layer is built when its part is on (cmake/igmpc_parts.cmake).
add_subdirectory(report)
if(IGMPC_BUILD_SCENARIO)
  add_subdirectory(scenario)
  add_subdirectory(experiments)
  add_subdirectory(bench)
endif()
if(IGMPC_BUILD_REFINER)
  add_subdirectory(refine)
endif()
if(IGMPC_BUILD_RUNTIME)
  add_subdirectory(runtime)
  add_subdirectory(dds)
  add_subdirectory(viewer)
  if(IGMPC_BUILD_SCENARIO)
    add_subdirectory(runtime_cli)
  endif()
endif()
