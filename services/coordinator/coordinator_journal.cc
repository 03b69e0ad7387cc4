#include "services/coordinator/coordinator_journal.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "igmpc/logging.h"

namespace igmpc::runtime {
namespace {

using nlohmann::json;

json posesJson(const std::vector<UavPose>& poses) {
  json out = json::array();
  for (const UavPose& pose : poses) {
    out.push_back({pose.x, pose.y, pose.altitude, pose.heading, pose.roll});
  }
  return out;
}

std::vector<UavPose> posesFrom(const json& in) {
  std::vector<UavPose> poses;
  for (const json& pose : in) {
    poses.push_back({pose.at(0).get<double>(), pose.at(1).get<double>(), pose.at(2).get<double>(),
                     pose.at(3).get<double>(), pose.at(4).get<double>()});
  }
  return poses;
}

std::string header(std::uint64_t mission_tag) {
  char tag[17];
  std::snprintf(tag, sizeof tag, "%016llx", static_cast<unsigned long long>(mission_tag));
  return json{{"igmpc_coordinator_journal", 1}, {"mission", tag}}.dump();
}

JournalStep stepFrom(const json& line) {
  JournalStep step;
  step.step = line.at("step").get<int>();
  step.poses = posesFrom(line.at("poses"));
  step.next_poses = posesFrom(line.at("next_poses"));
  for (const json& observation : line.at("observations")) {
    CameraObservation value;
    value.step = observation.at(0).get<int>();
    value.robot = RobotId(observation.at(1).get<int>());
    value.target = TargetId(observation.at(2).get<int>());
    value.measurement = {observation.at(3).get<double>(), observation.at(4).get<double>()};
    step.observations.push_back(value);
  }
  const json& planning = line.at("planning");
  step.planning = {planning.at(0).get<double>(), planning.at(1).get<int>(),
                   planning.at(2).get<int>(),    planning.at(3).get<bool>(),
                   planning.at(4).get<bool>(),   planning.at(5).get<bool>(),
                   planning.at(6).get<bool>()};
  step.budget_seconds = line.at("budget_seconds").get<double>();
  return step;
}

}  // namespace

CoordinatorJournal::CoordinatorJournal(std::string path, std::uint64_t mission_tag, bool resume)
    : path_(std::move(path)) {
  const std::string expected = header(mission_tag);
  bool keep = false;
  if (resume) {
    std::ifstream in(path_);
    std::string line;
    if (std::getline(in, line) && line == expected) {
      keep = true;
      int number = 1;
      while (std::getline(in, line)) {
        ++number;
        try {
          const JournalStep step = stepFrom(json::parse(line));
          steps_[step.step] = step;
        } catch (const std::exception& error) {
          // The last line of a killed coordinator may be cut: that step is recovered from the
          // durable topics instead, if they still hold it.
          log()->warn("coordinator: {}:{}: unreadable journal line ignored ({})", path_, number,
                      error.what());
        }
      }
      log()->info("coordinator: {} steps of the record read back from {}", steps_.size(), path_);
    } else if (in) {
      log()->warn("coordinator: {} is another mission's journal (or none): starting it anew",
                  path_);
    }
  }
  out_.open(path_, keep ? std::ios::app : std::ios::trunc);
  if (!keep) out_ << expected << '\n' << std::flush;
  if (!out_) {
    ++failed_writes_;
    log()->error(
        "coordinator: cannot write the journal {}: the record would not survive a "
        "restart of the coordinator",
        path_);
  }
}

void CoordinatorJournal::append(const JournalStep& step) {
  json observations = json::array();
  for (const CameraObservation& value : step.observations) {
    observations.push_back({value.step, value.robot.value, value.target.value,
                            value.measurement.x(), value.measurement.y()});
  }
  const PlanningSummary& planning = step.planning;
  const json line = {
      {"step", step.step},
      {"poses", posesJson(step.poses)},
      {"next_poses", posesJson(step.next_poses)},
      {"observations", observations},
      {"planning",
       {planning.seconds, planning.horizon_steps, planning.doublings, planning.timeout,
        planning.infeasible, planning.refinement_tried, planning.refinement_accepted}},
      {"budget_seconds", step.budget_seconds}};
  out_ << line.dump() << '\n' << std::flush;
  if (!out_) {
    if (failed_writes_++ == 0) {
      log()->error(
          "coordinator: writing the journal {} failed at step {}: the record of this "
          "and later steps would not survive a restart of the coordinator",
          path_, step.step);
    }
    out_.clear();
  }
}

}  // namespace igmpc::runtime
