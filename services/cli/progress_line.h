// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <string>

namespace igmpc::cli {

/// "0.0143 s", "3.14 s", "12.3 s", "4m05s", "2h07m": 3 or more significant digits.
std::string durationText(double seconds);

/// Progress of long work on stderr ("LABEL: step 12/50 (24%), elapsed 3.1 s, ETA 9.8 s"): one
/// line rewritten in place (at most 10 times a second) when stderr is a terminal, otherwise an
/// info log line at every tenth of the work (or at every item). Silent when the log level is
/// above info. Used by `igmpc run` (steps) and `igmpc experiment` (trials).
class ProgressLine {
 public:
  /// How often the log is written when stderr is not a terminal.
  enum class LogEvery { kTenth, kItem };
  /// `unit` names what is counted ("step", "trials").
  explicit ProgressLine(std::string label, std::string unit, LogEvery log_every = LogEvery::kTenth);

  /// `done` of `total` are done, one more than at the call before; a line ends when
  /// done == total. What was done before the first call (a resumed experiment's reused trials)
  /// is counted but not in the rate the ETA is drawn from.
  void operator()(int done, int total);

 private:
  std::string label_;
  std::string unit_;
  int already_ = -1;  // done before the first call; -1 until it comes
  LogEvery log_every_;
  bool terminal_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
  int last_tenth_ = 0;
};

}  // namespace igmpc::cli
