// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/run_record_io.h"

#include <google/protobuf/util/json_util.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "igmpc/core/error.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/input_file.h"
#include "igmpc/scenario/run_record.pb.h"

namespace igmpc {
namespace {

namespace pb = igmpc::proto;

/// The run.json format this code writes (RunRecord.version); it reads this one and versions 1
/// (no violation causes: they read as zero) and 2 (no gaps).
constexpr int kRunRecordVersion = 4;
constexpr int kOldestReadableVersion = 1;

/// Width shared by every row of `rows`, which must be non-empty and equal; 0 if there are none.
int rowWidth(const std::vector<std::vector<double>>& rows, const std::string& what) {
  if (rows.empty()) return 0;
  const std::size_t width = rows.front().size();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].empty() || rows[k].size() != width) {
      throw InvalidArgument("runRecordToJson: " + what + "[" + std::to_string(k) + "] has " +
                            std::to_string(rows[k].size()) + " numbers, expected " +
                            std::to_string(width) + " as in row 0 (rows must be equal, non-empty)");
    }
  }
  return static_cast<int>(width);
}

template <typename Repeated>
void appendRows(const std::vector<std::vector<double>>& rows, Repeated* flat) {
  for (const std::vector<double>& row : rows) flat->Add(row.begin(), row.end());
}

pb::Zone zoneMessage(const ZoneRecord& zone) {
  pb::Zone message;
  message.set_target(zone.target.value);
  message.set_centre_x(zone.centre_x);
  message.set_centre_y(zone.centre_y);
  message.set_radius(zone.radius);
  return message;
}

ViolationCause causeNamed(const std::string& name, const std::string& source) {
  for (ViolationCause cause :
       {ViolationCause::kAvoidable, ViolationCause::kStartInside, ViolationCause::kEstimateJump}) {
    if (name == violationCauseName(cause)) return cause;
  }
  throw std::runtime_error(source + ": violation_events: unknown cause '" + name + "'");
}

ZoneRecord zoneRecord(const pb::Zone& message) {
  return {TargetId(message.target()), message.centre_x(), message.centre_y(), message.radius()};
}

/// Finds the first number of a record that is not finite and says where it is.
class FiniteCheck {
 public:
  void number(const std::string& field, double value) {
    if (problem_.empty() && !std::isfinite(value)) {
      problem_ = field + " is " + (std::isnan(value) ? "NaN" : "infinite");
    }
  }
  /// A per-step list: element k belongs to step k.
  void perStep(const std::string& field, const std::vector<double>& values) {
    for (std::size_t k = 0; k < values.size() && problem_.empty(); ++k) {
      number(field + " at step " + std::to_string(k), values[k]);
    }
  }
  /// Rows of numbers, row k at step k (poses, controls, estimates).
  void rowsPerStep(const std::string& field, const std::vector<std::vector<double>>& rows) {
    for (std::size_t k = 0; k < rows.size() && problem_.empty(); ++k) {
      for (std::size_t i = 0; i < rows[k].size(); ++i) {
        number(field + "[" + std::to_string(i) + "] at step " + std::to_string(k), rows[k][i]);
      }
    }
  }
  void list(const std::string& field, const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      number(field + "[" + std::to_string(i) + "]", values[i]);
    }
  }
  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
};

/// Throws if any number of `record` is NaN or infinite, or a final matrix has a negative
/// eigenvalue: JSON has no non-finite numbers (the printer would write strings), and a record
/// holding one comes from a computation that broke down, so its summary cannot be trusted
/// either.
void requireSoundNumbers(const MissionRecord& record) {
  FiniteCheck check;
  check.number("step_seconds", record.step_seconds);
  check.perStep("objective_values", record.objective_values);
  check.number("final_objective_value", record.final_objective_value);
  check.perStep("planning_seconds", record.planning_seconds);
  check.perStep("deadline_seconds", record.deadline_seconds);
  check.perStep("deadline_overrun_seconds", record.deadline_overrun_seconds);
  for (const ViolationEvent& event : record.violation_events) {
    check.number("violation_events (robot " + std::to_string(event.robot.value) + ", step " +
                     std::to_string(event.step) + ").depth",
                 event.depth);
  }
  check.number("area_min_x", record.area_min_x);
  check.number("area_min_y", record.area_min_y);
  check.number("area_max_x", record.area_max_x);
  check.number("area_max_y", record.area_max_y);
  for (std::size_t r = 0; r < record.robots.size(); ++r) {
    const RobotTrack& track = record.robots[r];
    const std::string name =
        "robots[" + std::to_string(r) + "] (robot " + std::to_string(track.id.value) + ")";
    check.rowsPerStep(name + ".poses", track.poses);
    check.rowsPerStep(name + ".estimated_poses", track.estimated_poses);
    check.rowsPerStep(name + ".controls", track.controls);
  }
  for (std::size_t t = 0; t < record.targets.size(); ++t) {
    const TargetTrack& track = record.targets[t];
    const std::string name =
        "targets[" + std::to_string(t) + "] (target " + std::to_string(track.id.value) + ")";
    check.list(name + ".truth", track.truth);
    check.rowsPerStep(name + ".estimates", track.estimates);
    check.list(name + ".final_matrix", track.final_matrix);
  }
  for (std::size_t i = 0; i < record.observations.size(); ++i) {
    const ObservationRecord& observation = record.observations[i];
    check.list("observations[" + std::to_string(i) + "] (robot " +
                   std::to_string(observation.robot.value) + ", target " +
                   std::to_string(observation.target.value) + ", step " +
                   std::to_string(observation.step) + ").values",
               observation.values);
  }
  const auto zones = [&](const std::string& field, const std::vector<ZoneRecord>& list) {
    for (std::size_t z = 0; z < list.size(); ++z) {
      const std::string name = field + "[" + std::to_string(z) + "]";
      check.number(name + ".centre_x", list[z].centre_x);
      check.number(name + ".centre_y", list[z].centre_y);
      check.number(name + ".radius", list[z].radius);
    }
  };
  zones("initial_zones", record.initial_zones);
  zones("final_zones", record.final_zones);
  for (std::size_t i = 0; i < record.intermediate_zones.size(); ++i) {
    zones("intermediate_zones[" + std::to_string(i) + "] (step " +
              std::to_string(record.intermediate_zones[i].step) + ").zones",
          record.intermediate_zones[i].zones);
  }
  if (!check.problem().empty()) {
    throw std::runtime_error("run record of " + record.scenario + ": " + check.problem() +
                             "; not written (the computation broke down: see the ranges in "
                             "docs/scenarios.md)");
  }
  // An information or covariance matrix is positive semidefinite: a clearly negative eigenvalue
  // means the filter's arithmetic lost its precision (a target prior of 1e-9 m against 5 m made
  // the smallest eigenvalue of its information matrix negative), however plausible the rest.
  for (std::size_t t = 0; t < record.targets.size(); ++t) {
    const std::vector<double>& flat = record.targets[t].final_matrix;
    if (flat.empty()) continue;
    int rows = 0;
    while (static_cast<std::size_t>(rows * rows) < flat.size()) ++rows;
    if (static_cast<std::size_t>(rows * rows) != flat.size()) continue;  // toMessage refuses it.
    const Eigen::MatrixXd matrix = Eigen::Map<const Eigen::MatrixXd>(flat.data(), rows, rows);
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (matrix + matrix.transpose()),
                                                       Eigen::EigenvaluesOnly)
            .eigenvalues();
    const double largest = eigenvalues.cwiseAbs().maxCoeff();
    if (eigenvalues.minCoeff() < -1e-9 * largest) {
      throw std::runtime_error(
          "run record of " + record.scenario + ": targets[" + std::to_string(t) + "] (target " +
          std::to_string(record.targets[t].id.value) + ").final_matrix has the eigenvalue " +
          std::to_string(eigenvalues.minCoeff()) + ", but an " + record.matrix_kind +
          " matrix has none below 0; not written (the computation lost its precision: see the "
          "ranges in docs/scenarios.md)");
    }
  }
}

pb::RunRecord toMessage(const MissionRecord& record, bool include_timing) {
  pb::RunRecord message;
  message.set_version(kRunRecordVersion);
  message.set_scenario(record.scenario);
  message.set_mission(record.mission);
  message.set_strategy(record.strategy);
  message.set_horizon(record.horizon);
  message.set_options(record.options);
  message.set_seed(record.seed);
  message.set_steps(record.steps);
  message.set_step_seconds(record.step_seconds);
  message.set_matrix_kind(record.matrix_kind);
  for (const std::string& name : record.objective_names) message.add_objective_names(name);
  message.mutable_objective_values()->Add(record.objective_values.begin(),
                                          record.objective_values.end());
  message.set_final_objective_name(record.final_objective_name);
  message.set_final_objective_value(record.final_objective_value);
  if (include_timing) {
    message.mutable_planning_seconds()->Add(record.planning_seconds.begin(),
                                            record.planning_seconds.end());
  }
  message.mutable_horizon_steps()->Add(record.horizon_steps.begin(), record.horizon_steps.end());
  message.set_constraint_violations(record.constraint_violations);
  message.set_horizon_doublings(record.horizon_doublings);
  message.set_planner_timeouts(record.planner_timeouts);
  message.set_infeasible_steps(record.infeasible_steps);
  message.set_refinements_tried(record.refinements_tried);
  message.set_refinements_accepted(record.refinements_accepted);
  message.set_violations_avoidable(record.violations.avoidable);
  message.set_violations_start_inside(record.violations.start_inside);
  message.set_violations_estimate_jump(record.violations.estimate_jump);
  message.set_area_violation_steps(record.violations.area);
  for (const ViolationEvent& event : record.violation_events) {
    pb::ViolationEvent* out = message.add_violation_events();
    out->set_step(event.step);
    out->set_robot(event.robot.value);
    out->set_area(!event.target.has_value());
    out->set_target(event.target ? event.target->value : 0);
    out->set_cause(violationCauseName(event.cause));
    out->set_depth(event.depth);
  }
  message.mutable_deadline_seconds()->Add(record.deadline_seconds.begin(),
                                          record.deadline_seconds.end());
  if (include_timing) {
    for (bool met : record.deadline_met) message.add_deadline_met(met);
    message.mutable_deadline_overrun_seconds()->Add(record.deadline_overrun_seconds.begin(),
                                                    record.deadline_overrun_seconds.end());
    message.set_deadlines_missed(record.deadlines_missed);
  }
  message.mutable_unplanned_steps()->Add(record.unplanned_steps.begin(),
                                         record.unplanned_steps.end());
  message.mutable_missing_steps()->Add(record.missing_steps.begin(), record.missing_steps.end());
  message.set_interrupted(record.interrupted);
  message.set_planned_steps(record.planned_steps);
  if (!record.provenance.empty()) {
    const RecordProvenance& from = record.provenance;
    pb::Provenance* to = message.mutable_provenance();
    to->set_igmpc_version(from.igmpc_version);
    to->set_commit(from.commit);
    to->set_tree(from.tree);
    to->set_build_type(from.build_type);
    to->set_command_line(from.command_line);
    to->set_started_at_utc(from.started_at_utc);
    to->set_scenario_path(from.scenario_path);
    to->set_scenario_text(from.scenario_text);
    to->set_overrides(from.overrides);
  }
  message.set_area_min_x(record.area_min_x);
  message.set_area_min_y(record.area_min_y);
  message.set_area_max_x(record.area_max_x);
  message.set_area_max_y(record.area_max_y);

  for (std::size_t r = 0; r < record.robots.size(); ++r) {
    const RobotTrack& track = record.robots[r];
    const std::string name = "robots[" + std::to_string(r) + "]";
    const int pose_size = rowWidth(track.poses, name + ".poses");
    const int estimated_size = rowWidth(track.estimated_poses, name + ".estimated_poses");
    if (pose_size != 0 && estimated_size != 0 && pose_size != estimated_size) {
      throw InvalidArgument("runRecordToJson: " + name + ": estimated poses have " +
                            std::to_string(estimated_size) + " numbers, poses " +
                            std::to_string(pose_size) + " (they must match)");
    }
    pb::RobotTrack* out = message.add_robots();
    out->set_id(track.id.value);
    out->set_pose_size(pose_size != 0 ? pose_size : estimated_size);
    appendRows(track.poses, out->mutable_poses());
    appendRows(track.estimated_poses, out->mutable_estimated_poses());
    out->set_control_size(rowWidth(track.controls, name + ".controls"));
    appendRows(track.controls, out->mutable_controls());
  }

  for (std::size_t t = 0; t < record.targets.size(); ++t) {
    const TargetTrack& track = record.targets[t];
    const std::string name = "targets[" + std::to_string(t) + "]";
    pb::TargetTrack* out = message.add_targets();
    out->set_id(track.id.value);
    out->mutable_truth()->Add(track.truth.begin(), track.truth.end());
    std::size_t estimate_size = 0;
    for (std::size_t k = 0; k < track.estimates.size(); ++k) {
      const std::vector<double>& estimate = track.estimates[k];
      out->add_has_estimate(!estimate.empty());
      if (estimate.empty()) continue;
      if (estimate_size == 0) estimate_size = estimate.size();
      if (estimate.size() != estimate_size) {
        throw InvalidArgument("runRecordToJson: " + name + ".estimates[" + std::to_string(k) +
                              "] has " + std::to_string(estimate.size()) + " numbers, expected " +
                              std::to_string(estimate_size));
      }
      out->mutable_estimates()->Add(estimate.begin(), estimate.end());
    }
    out->set_estimate_size(static_cast<int>(estimate_size));
    int rows = 0;
    while (rows * rows < static_cast<int>(track.final_matrix.size())) ++rows;
    if (rows * rows != static_cast<int>(track.final_matrix.size())) {
      throw InvalidArgument("runRecordToJson: " + name + ".final_matrix has " +
                            std::to_string(track.final_matrix.size()) +
                            " numbers, expected a square matrix");
    }
    out->set_final_matrix_rows(rows);
    out->mutable_final_matrix()->Add(track.final_matrix.begin(), track.final_matrix.end());
  }

  for (const ObservationRecord& observation : record.observations) {
    pb::Observation* out = message.add_observations();
    out->set_step(observation.step);
    out->set_robot(observation.robot.value);
    out->set_target(observation.target.value);
    out->mutable_values()->Add(observation.values.begin(), observation.values.end());
  }
  for (const ZoneRecord& zone : record.initial_zones)
    *message.add_initial_zones() = zoneMessage(zone);
  for (const ZoneRecord& zone : record.final_zones) *message.add_final_zones() = zoneMessage(zone);
  for (const ZonesAtStep& at_step : record.intermediate_zones) {
    pb::ZonesAtStep& zones = *message.add_intermediate_zones();
    zones.set_step(at_step.step);
    for (const ZoneRecord& zone : at_step.zones) *zones.add_zones() = zoneMessage(zone);
  }
  return message;
}

/// Splits a flat row-major list into rows of `width`; throws naming the field if it does not
/// divide evenly.
template <typename Repeated>
std::vector<std::vector<double>> rows(const Repeated& flat, int width, const std::string& what,
                                      const std::string& source) {
  std::vector<std::vector<double>> result;
  if (flat.empty()) return result;
  if (width <= 0 || flat.size() % width != 0) {
    throw std::runtime_error(source + ": " + what + ": " + std::to_string(flat.size()) +
                             " numbers do not form rows of " + std::to_string(width));
  }
  for (int start = 0; start < flat.size(); start += width) {
    result.emplace_back(flat.begin() + start, flat.begin() + start + width);
  }
  return result;
}

MissionRecord fromMessage(const pb::RunRecord& message, const std::string& source) {
  if (message.version() < kOldestReadableVersion || message.version() > kRunRecordVersion) {
    throw std::runtime_error(
        source + ": version: must be " + std::to_string(kOldestReadableVersion) + " to " +
        std::to_string(kRunRecordVersion) + " (the run.json formats this igmpc reads), got " +
        std::to_string(message.version()));
  }
  MissionRecord record;
  record.scenario = message.scenario();
  record.mission = message.mission();
  record.strategy = message.strategy();
  record.horizon = message.horizon();
  record.options = message.options();
  record.seed = message.seed();
  record.steps = message.steps();
  record.step_seconds = message.step_seconds();
  record.matrix_kind = message.matrix_kind();
  record.objective_names.assign(message.objective_names().begin(), message.objective_names().end());
  record.objective_values.assign(message.objective_values().begin(),
                                 message.objective_values().end());
  record.final_objective_name = message.final_objective_name();
  record.final_objective_value = message.final_objective_value();
  record.planning_seconds.assign(message.planning_seconds().begin(),
                                 message.planning_seconds().end());
  record.horizon_steps.assign(message.horizon_steps().begin(), message.horizon_steps().end());
  record.constraint_violations = message.constraint_violations();
  record.horizon_doublings = message.horizon_doublings();
  record.planner_timeouts = message.planner_timeouts();
  record.infeasible_steps = message.infeasible_steps();
  record.refinements_tried = message.refinements_tried();
  record.refinements_accepted = message.refinements_accepted();
  record.violations = {message.violations_avoidable(), message.violations_start_inside(),
                       message.violations_estimate_jump(), message.area_violation_steps()};
  for (const pb::ViolationEvent& in : message.violation_events()) {
    record.violation_events.push_back(
        {in.step(), RobotId(in.robot()),
         in.area() ? std::nullopt : std::optional<TargetId>(TargetId(in.target())),
         causeNamed(in.cause(), source), in.depth()});
  }
  record.deadline_seconds.assign(message.deadline_seconds().begin(),
                                 message.deadline_seconds().end());
  record.deadline_met.assign(message.deadline_met().begin(), message.deadline_met().end());
  record.deadline_overrun_seconds.assign(message.deadline_overrun_seconds().begin(),
                                         message.deadline_overrun_seconds().end());
  record.deadlines_missed = message.deadlines_missed();
  record.unplanned_steps.assign(message.unplanned_steps().begin(), message.unplanned_steps().end());
  record.missing_steps.assign(message.missing_steps().begin(), message.missing_steps().end());
  record.interrupted = message.interrupted();
  record.planned_steps = message.planned_steps();
  if (message.has_provenance()) {
    const pb::Provenance& from = message.provenance();
    record.provenance = {from.igmpc_version(), from.commit(),        from.tree(),
                         from.build_type(),    from.command_line(),  from.started_at_utc(),
                         from.scenario_path(), from.scenario_text(), from.overrides()};
  }
  record.area_min_x = message.area_min_x();
  record.area_min_y = message.area_min_y();
  record.area_max_x = message.area_max_x();
  record.area_max_y = message.area_max_y();

  for (int r = 0; r < message.robots_size(); ++r) {
    const pb::RobotTrack& in = message.robots(r);
    const std::string name = "robots[" + std::to_string(r) + "]";
    RobotTrack track;
    track.id = RobotId(in.id());
    track.poses = rows(in.poses(), in.pose_size(), name + ".poses", source);
    track.estimated_poses =
        rows(in.estimated_poses(), in.pose_size(), name + ".estimated_poses", source);
    track.controls = rows(in.controls(), in.control_size(), name + ".controls", source);
    record.robots.push_back(std::move(track));
  }
  for (int t = 0; t < message.targets_size(); ++t) {
    const pb::TargetTrack& in = message.targets(t);
    const std::string name = "targets[" + std::to_string(t) + "]";
    TargetTrack track;
    track.id = TargetId(in.id());
    track.truth.assign(in.truth().begin(), in.truth().end());
    const std::vector<std::vector<double>> estimates =
        rows(in.estimates(), in.estimate_size(), name + ".estimates", source);
    std::size_t next = 0;
    for (bool present : in.has_estimate()) {
      if (!present) {
        track.estimates.emplace_back();
        continue;
      }
      if (next == estimates.size()) break;
      track.estimates.push_back(estimates[next++]);
    }
    if (next != estimates.size() ||
        track.estimates.size() != static_cast<std::size_t>(in.has_estimate_size())) {
      throw std::runtime_error(source + ": " + name + ": " + std::to_string(estimates.size()) +
                               " estimates do not match the steps marked in has_estimate");
    }
    if (in.final_matrix_size() != in.final_matrix_rows() * in.final_matrix_rows()) {
      throw std::runtime_error(source + ": " + name +
                               ".final_matrix: " + std::to_string(in.final_matrix_size()) +
                               " numbers, expected " + std::to_string(in.final_matrix_rows()) +
                               " x " + std::to_string(in.final_matrix_rows()));
    }
    track.final_matrix.assign(in.final_matrix().begin(), in.final_matrix().end());
    record.targets.push_back(std::move(track));
  }
  for (const pb::Observation& in : message.observations()) {
    record.observations.push_back({in.step(), RobotId(in.robot()), TargetId(in.target()),
                                   std::vector<double>(in.values().begin(), in.values().end())});
  }
  for (const pb::Zone& zone : message.initial_zones())
    record.initial_zones.push_back(zoneRecord(zone));
  for (const pb::Zone& zone : message.final_zones()) record.final_zones.push_back(zoneRecord(zone));
  for (const pb::ZonesAtStep& zones : message.intermediate_zones()) {
    ZonesAtStep& at_step = record.intermediate_zones.emplace_back();
    at_step.step = zones.step();
    for (const pb::Zone& zone : zones.zones()) at_step.zones.push_back(zoneRecord(zone));
  }
  return record;
}

}  // namespace

std::string runRecordToJson(const MissionRecord& record, bool include_timing) {
  requireSoundNumbers(record);
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(toMessage(record, include_timing),
                                                                  &json, options);
  if (!status.ok()) {
    throw std::runtime_error("runRecordToJson: cannot print the record: " +
                             std::string(status.message()));
  }
  json += '\n';
  return json;
}

MissionRecord runRecordFromJson(const std::string& json, const std::string& source) {
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  pb::RunRecord message;
  const auto status = google::protobuf::util::JsonStringToMessage(json, &message, options);
  if (!status.ok()) {
    throw std::runtime_error(source + ": not a run record: " + std::string(status.message()));
  }
  return fromMessage(message, source);
}

void writeRunRecord(const MissionRecord& record, const std::string& path) {
  // Readers never see a half-written run.json (a sibling, flushed to disk, renamed into place).
  writeTextFile(path, runRecordToJson(record));
}

MissionRecord readRunRecord(const std::string& path) {
  return runRecordFromJson(readInputFile(path, kMaxRunRecordBytes, "a run record"), path);
}

}  // namespace igmpc
