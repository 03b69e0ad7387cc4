// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/run_report.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>

#include "igmpc/report/html_page.h"
#include "igmpc/report/number_format.h"
#include "igmpc/report/objective_figure.h"
#include "igmpc/report/path_figure.h"
#include "igmpc/report/target_uncertainty.h"

namespace igmpc {
namespace {

using report::formatFixed;
using report::formatNumber;

constexpr const char* kMissing = "\u2014";  // EM DASH

std::string coordinates(const std::vector<double>& values) {
  std::string text = "(";
  for (std::size_t i = 0; i < values.size(); ++i) {
    text += (i == 0 ? "" : ", ") + formatFixed(values[i], 2);
  }
  return text + ")";
}

/// A pose with its heading wrapped to (-pi, pi] (index 3 of a geolocation pose, 2 of SPLAM's).
std::string poseText(const MissionRecord& record, std::vector<double> pose) {
  const std::size_t heading = record.mission == "geolocation" ? 3 : 2;
  if (pose.size() > heading && std::isfinite(pose[heading])) {
    pose[heading] = std::remainder(pose[heading], 2.0 * std::numbers::pi);
  }
  return coordinates(pose);
}

std::string milliseconds(double seconds) { return formatNumber(1000.0 * seconds, 3) + " ms"; }

double pathLength(const std::vector<std::vector<double>>& poses) {
  double length = 0.0;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    if (poses[k].size() < 2 || poses[k - 1].size() < 2) continue;
    length += std::hypot(poses[k][0] - poses[k - 1][0], poses[k][1] - poses[k - 1][1]);
  }
  return length;
}

std::string robotName(const MissionRecord& record, RobotId id) {
  return (record.mission == "geolocation" ? "UAV " : "robot ") + std::to_string(id.value);
}

ReportTable robotTable(const MissionRecord& record) {
  const bool estimated =
      std::any_of(record.robots.begin(), record.robots.end(),
                  [](const RobotTrack& r) { return !r.estimated_poses.empty(); });
  const std::string pose = record.mission == "geolocation"
                               ? "final pose (x, y, altitude [m], heading, roll [rad])"
                               : "final pose (x, y [m], heading [rad])";
  ReportTable table{"Robots", {"robot", "poses", "path length [m]", pose}, {}};
  if (estimated) table.header.push_back("final position error [m]");
  for (const RobotTrack& robot : record.robots) {
    std::vector<std::string> row = {
        robotName(record, robot.id), std::to_string(robot.poses.size()),
        formatFixed(pathLength(robot.poses), 1),
        robot.poses.empty() ? std::string(kMissing) : poseText(record, robot.poses.back())};
    if (estimated) {
      const bool both = !robot.poses.empty() && !robot.estimated_poses.empty() &&
                        robot.poses.back().size() >= 2 && robot.estimated_poses.back().size() >= 2;
      row.push_back(
          both ? formatNumber(std::hypot(robot.estimated_poses.back()[0] - robot.poses.back()[0],
                                         robot.estimated_poses.back()[1] - robot.poses.back()[1]),
                              3)
               : std::string(kMissing));
    }
    table.rows.push_back(row);
  }
  return table;
}

}  // namespace

ReportParameters summaryRows(const MissionRecord& record) {
  const std::vector<double>& times = record.planning_seconds;
  const double mean_time =
      times.empty() ? 0.0 : std::accumulate(times.begin(), times.end(), 0.0) / times.size();
  const double max_time = times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
  int detected = 0;
  for (const TargetTrack& target : record.targets)
    detected += report::finalEstimate(target) ? 1 : 0;
  ReportParameters rows = {
      {"scenario", record.scenario},
      {"mission", record.mission},
      {"strategy", record.strategy},
      {"horizon N", std::to_string(record.horizon)},
      {"control options Nw", std::to_string(record.options)},
      {"seed", std::to_string(record.seed)},
      {"steps T", std::to_string(record.steps) + " of " + formatNumber(record.step_seconds) + " s"},
      {"robots", std::to_string(record.robots.size())},
      {"targets detected",
       std::to_string(detected) + " of " + std::to_string(record.targets.size())},
      {"observations", std::to_string(record.observations.size())},
      {"final objective", (record.final_objective_name.empty() ? std::string("objective")
                                                               : record.final_objective_name) +
                              " = " + formatNumber(record.final_objective_value, 5)},
      {"constraint violations", std::to_string(record.constraint_violations)},
      {"horizon doublings", std::to_string(record.horizon_doublings)},
      {"infeasible steps", std::to_string(record.infeasible_steps)},
      {"refinements tried / accepted", std::to_string(record.refinements_tried) + " / " +
                                           std::to_string(record.refinements_accepted)},
      {"planner timeouts", std::to_string(record.planner_timeouts)},
      {"planning time mean / max", times.empty()
                                       ? std::string(kMissing)
                                       : milliseconds(mean_time) + " / " + milliseconds(max_time)},
  };
  return rows;
}

ReportTable targetTable(const MissionRecord& record) {
  const bool three_d = std::any_of(record.targets.begin(), record.targets.end(),
                                   [](const TargetTrack& t) { return t.truth.size() >= 3; });
  const std::string thing = record.mission == "geolocation" ? "target" : "feature";
  ReportTable table{"Targets: truth, final estimate and final uncertainty",
                    {thing, "truth [m]", "final estimate [m]", "error [m]"},
                    {}};
  if (three_d) table.header.push_back("horizontal error [m]");
  table.header.push_back(three_d ? "stddev (x, y, z) [m]" : "stddev (x, y) [m]");
  for (const TargetTrack& target : record.targets) {
    std::vector<std::string> row = {std::to_string(target.id.value), coordinates(target.truth)};
    const std::optional<std::vector<double>> estimate = report::finalEstimate(target);
    if (!estimate) {
      row.insert(row.end(), {"not detected", kMissing});
      if (three_d) row.push_back(kMissing);
      row.push_back(kMissing);
      table.rows.push_back(row);
      continue;
    }
    row.push_back(coordinates(*estimate));
    const std::size_t dimensions = std::min(estimate->size(), target.truth.size());
    double squared = 0.0, horizontal = 0.0;
    for (std::size_t axis = 0; axis < dimensions; ++axis) {
      const double difference = (*estimate)[axis] - target.truth[axis];
      squared += difference * difference;
      if (axis < 2) horizontal += difference * difference;
    }
    row.push_back(formatNumber(std::sqrt(squared), 3));
    if (three_d) row.push_back(formatNumber(std::sqrt(horizontal), 3));
    std::string stddev = kMissing;
    if (!target.final_matrix.empty()) {
      if (const std::optional<Eigen::MatrixXd> covariance =
              report::finalCovariance(target, record.matrix_kind)) {
        stddev = "(";
        for (Eigen::Index axis = 0; axis < covariance->rows(); ++axis) {
          stddev += (axis == 0 ? "" : ", ") +
                    formatNumber(std::sqrt(std::max((*covariance)(axis, axis), 0.0)), 3);
        }
        stddev += ")";
      } else {
        stddev = "unbounded";
      }
    }
    row.push_back(stddev);
    table.rows.push_back(row);
  }
  return table;
}

std::string runReportHtml(const MissionRecord& record, const ReportExtras& extras) {
  const std::string name = record.scenario.empty() ? std::string("mission") : record.scenario;
  report::HtmlPage page("igmpc run: " + name,
                        record.mission + " mission, " + record.strategy +
                            " strategy, N = " + std::to_string(record.horizon) + ", seed " +
                            std::to_string(record.seed));
  page.heading("Summary");
  page.parameters(summaryRows(record), "", 2);
  page.heading("Top view");
  const bool geolocation = record.mission == "geolocation";
  page.figure({std::string("Paths seen from above") +
                   (geolocation ? ", each step the arc the UAV flew" : "") +
                   (record.steps >= 2 && !record.robots.empty()
                        ? ", ticked and numbered every " +
                              std::to_string(report::pathStepTickInterval(record.steps)) + " steps"
                        : std::string()) +
                   ". Crosses are true " + (geolocation ? "targets" : "features") +
                   ", dots final estimates with their 95% horizontal uncertainty ellipses; "
                   "dashed circles are the initial no-go zones, solid circles the final ones" +
                   (record.intermediate_zones.empty()
                        ? std::string(".")
                        : ", lighter dotted circles the zones at the steps the legend names.") +
                   (record.mission == "splam" ? " Dashed paths are the filter's estimates." : ""),
               pathFigureSvg(record)});
  page.heading("Objective");
  page.figure({"Objective value after the update of each step.", objectiveFigureSvg(record)});
  page.heading("Targets");
  page.table(targetTable(record));
  page.table(robotTable(record));
  if (!extras.parameters.empty()) {
    page.heading("Parameters");
    page.parameters(extras.parameters, "", extras.parameters.size() > 8 ? 2 : 1);
  }
  if (!extras.tables.empty() || !extras.figures.empty() || !extras.notes.empty()) {
    page.heading("More");
    page.paragraphs(extras.notes);
    for (const ReportTable& table : extras.tables) page.table(table);
    for (const ReportFigure& figure : extras.figures) page.figure(figure);
  }
  return page.finish();
}

}  // namespace igmpc
