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
  igmpc/mission/geolocation_mission.cc
  igmpc/mission/geolocation_recorder.cc
  igmpc/mission/geolocation_step.cc
  igmpc/mission/mission_record.cc
  igmpc/mission/objective_schedule.cc
  igmpc/mission/splam_mission.cc
  igmpc/mission/truth_linearised_covariance.cc
  igmpc/models/uav_model.cc
  igmpc/models/unicycle_model.cc
  igmpc/objectives/objective.cc
  igmpc/planning/coordinate_descent_planner.cc
  igmpc/planning/geolocation_planner.cc
  igmpc/planning/geolocation_prediction.cc
  igmpc/planning/geolocation_safe_manoeuvre.cc
  igmpc/planning/plan.cc
  igmpc/planning/plan_refiner.cc
  igmpc/planning/splam_prediction.cc
  igmpc/planning/strategy.cc
  igmpc/planning/zone_shift.cc
  igmpc/sensors/bearing_elevation_camera.cc
  igmpc/sensors/range_bearing_sensor.cc
  igmpc/simulation/geolocation_simulator.cc
  igmpc/simulation/splam_simulator.cc
)
add_library(igmpc::core ALIAS igmpc_core)
target_include_directories(igmpc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(igmpc_core PUBLIC Eigen3::Eigen PRIVATE igmpc_warnings)

add_library(igmpc_logging logging/igmpc/logging.cc)
add_library(igmpc::logging ALIAS igmpc_logging)
target_include_directories(igmpc_logging PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/logging)
target_link_libraries(igmpc_logging PUBLIC spdlog::spdlog PRIVATE igmpc_warnings)

#   igmpc::report    SVG figures and the self-contained report.html of a run or experiment.
#   igmpc::dds       the Fast DDS adapter (generated types, conversions, transports).
foreach(layer scenario refine report dds)
  add_subdirectory(igmpc/${layer})
endforeach()
