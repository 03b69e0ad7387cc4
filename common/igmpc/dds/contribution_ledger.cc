#include "igmpc/dds/contribution_ledger.h"

#include <algorithm>
#include <iterator>

namespace igmpc::dds {

bool ContributionLedger::admit(RobotId robot, std::int64_t sequence_number) {
  if (!admitted_[robot.value].insert(sequence_number).second) {
    ++duplicates_;
    return false;
  }
  return true;
}

std::int64_t ContributionLedger::report(const StepReportSample& report) {
  std::map<int, Range>& reports = reports_[report.robot.value];
  if (reports.contains(report.step)) return 0;
  std::int64_t skipped = 0;
  // Compare with the nearest earlier step's report: numbers between the two were never sent.
  // The first report seen has nothing to compare with (earlier steps may have had nothing).
  const auto next = reports.lower_bound(report.step);
  if (next != reports.begin()) {
    const Range& previous = std::prev(next)->second;
    skipped = std::max<std::int64_t>(0, report.first_sequence_number - previous.end);
  }
  reports[report.step] = {report.first_sequence_number, report.end_sequence_number};
  gaps_ += skipped;
  return skipped;
}

bool ContributionLedger::hasReport(RobotId robot, int step) const {
  const auto robot_reports = reports_.find(robot.value);
  return robot_reports != reports_.end() && robot_reports->second.contains(step);
}

bool ContributionLedger::complete(RobotId robot, int step) const {
  return hasReport(robot, step) && missing(robot, step).empty();
}

std::vector<std::int64_t> ContributionLedger::missing(RobotId robot, int step) const {
  std::vector<std::int64_t> numbers;
  const auto robot_reports = reports_.find(robot.value);
  if (robot_reports == reports_.end()) return numbers;
  const auto range = robot_reports->second.find(step);
  if (range == robot_reports->second.end()) return numbers;
  const auto admitted = admitted_.find(robot.value);
  for (std::int64_t number = range->second.first; number < range->second.end; ++number) {
    if (admitted == admitted_.end() || !admitted->second.contains(number)) {
      numbers.push_back(number);
    }
  }
  return numbers;
}

}  // namespace igmpc::dds
