// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>

namespace igmpc::runtime {

/// A runtime process's record of its mission, one line per step, appended and flushed as the
/// mission goes, so that the process restarted with the same output folder can take up where it
/// was (the coordinator's record, the simulator's world: docs/reliability.md). The first line
/// names the mission (its tag, mission_identity.h); a line is "<step> <payload>", the payload
/// being the caller's (JSON, one line). A journal not resumed is begun anew; one of another
/// mission is first set aside (renamed PATH.other-mission), never overwritten.
class StepJournal {
 public:
  /// `kind` names the journal in its header and the logs ("coordinator", "simulator").
  /// `resume`: read what a process of mission `mission_tag` wrote to `path` before; otherwise,
  /// or if the file is another mission's or absent, start it empty.
  StepJournal(std::string path, std::string kind, std::uint64_t mission_tag, bool resume);

  /// The payloads read back on resuming, by step (a later line of a step wins). A last line cut
  /// by a kill is ignored and removed from the file (so that the next append starts a line of
  /// its own), an unreadable line ignored, each with a warning naming its line.
  const std::map<int, std::string>& steps() const { return steps_; }
  /// Appends the payload of `step` and flushes it. A failed write is logged (the first) and
  /// counted: that step would not survive a restart.
  void append(int step, const std::string& payload);
  int failedWrites() const { return failed_writes_; }
  const std::string& path() const { return path_; }

 private:
  // Reads the lines of `text` from `begin` into steps_; removes a cut last line from the file.
  void readBack(const std::string& text, std::size_t begin);
  // Renames another mission's journal to PATH.other-mission.
  void setAside() const;

  std::string path_;
  std::string kind_;
  std::ofstream out_;
  std::map<int, std::string> steps_;
  int failed_writes_ = 0;
};

}  // namespace igmpc::runtime
