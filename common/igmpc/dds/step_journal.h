#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>

namespace igmpc::dds {

/// A runtime process's record of its mission, one line per step, appended and flushed as the
/// mission goes, so that the process restarted with the same output folder can take up where it
/// was (the coordinator's record, the simulator's world: docs/reliability.md). The first line
/// names the mission (its tag, mission_identity.h); a line is "<step> <payload>", the payload
/// being the caller's (JSON, one line). A journal of another mission, or one not resumed, is
/// begun anew.
class StepJournal {
 public:
  /// `kind` names the journal in its header and the logs ("coordinator", "simulator").
  /// `resume`: read what a process of mission `mission_tag` wrote to `path` before; otherwise,
  /// or if the file is another mission's or absent, start it empty.
  StepJournal(std::string path, std::string kind, std::uint64_t mission_tag, bool resume);

  /// The payloads read back on resuming, by step (a later line of a step wins). A last line cut
  /// by a kill is ignored, with a warning.
  const std::map<int, std::string>& steps() const { return steps_; }
  /// Appends the payload of `step` and flushes it. A failed write is logged (the first) and
  /// counted: that step would not survive a restart.
  void append(int step, const std::string& payload);
  int failedWrites() const { return failed_writes_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string kind_;
  std::ofstream out_;
  std::map<int, std::string> steps_;
  int failed_writes_ = 0;
};

}  // namespace igmpc::dds
