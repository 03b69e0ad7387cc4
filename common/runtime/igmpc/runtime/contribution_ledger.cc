// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/contribution_ledger.h"

namespace igmpc::runtime {

bool ContributionLedger::admit(RobotId robot, std::int64_t sequence_number) {
  if (!admitted_[robot].insert(sequence_number).second) {
    ++duplicates_;
    return false;
  }
  return true;
}

bool ContributionLedger::report(const StepReportSample& report) {
  return reports_[report.robot]
      .try_emplace(report.step, Range{report.first_sequence_number, report.end_sequence_number})
      .second;
}

bool ContributionLedger::hasReport(RobotId robot, int step) const {
  const auto robot_reports = reports_.find(robot);
  return robot_reports != reports_.end() && robot_reports->second.contains(step);
}

bool ContributionLedger::complete(RobotId robot, int step) const {
  return hasReport(robot, step) && missing(robot, step).empty();
}

bool ContributionLedger::reportedAfter(RobotId robot, int step) const {
  const auto robot_reports = reports_.find(robot);
  return robot_reports != reports_.end() &&
         robot_reports->second.upper_bound(step) != robot_reports->second.end();
}

bool ContributionLedger::completeThrough(RobotId robot, int step) const {
  const auto robot_reports = reports_.find(robot);
  if (robot_reports == reports_.end()) return true;
  for (auto it = robot_reports->second.begin();
       it != robot_reports->second.end() && it->first <= step; ++it) {
    if (!complete(robot, it->first)) return false;
  }
  return true;
}

std::vector<std::int64_t> ContributionLedger::missing(RobotId robot, int step) const {
  std::vector<std::int64_t> numbers;
  const auto robot_reports = reports_.find(robot);
  if (robot_reports == reports_.end()) return numbers;
  const auto range = robot_reports->second.find(step);
  if (range == robot_reports->second.end()) return numbers;
  const auto admitted = admitted_.find(robot);
  for (std::int64_t number = range->second.first; number < range->second.end; ++number) {
    if (admitted == admitted_.end() || !admitted->second.contains(number)) {
      numbers.push_back(number);
    }
  }
  return numbers;
}

}  // namespace igmpc::runtime
