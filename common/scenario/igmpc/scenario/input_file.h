// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace igmpc {

/// A file named as input could not be read whole: it is missing or unreadable, it is not a
/// regular file, or it is larger than its kind of file may be. The message is one line naming
/// the path and what failed (with the system's reason where there is one).
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Largest scenario file read [bytes]. A scenario of 256 targets (the wire bound) and a thousand
/// UAVs, commented, is under 1 MB; the cap keeps `igmpc run /dev/urandom`-like mistakes (a huge
/// file named by accident) from filling the memory.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{4} << 20;
/// Largest run record read [bytes]: a 1000-step SPLAM run.json is a few MB; the parser needs
/// several times the file's size in memory.
inline constexpr std::size_t kMaxRunRecordBytes = std::size_t{1} << 30;

/// The whole text of the regular file at `path`, which must hold at most `max_bytes`. Devices,
/// FIFOs, sockets and directories are refused before anything is read from them (opening does
/// not wait for a FIFO's writer), so a scenario or record path can never block the process or
/// read without end. Throws InputFileError: "PATH: cannot open: <reason>", "PATH: not a regular
/// file (a FIFO)", "PATH: larger than the N bytes <what> may have (M bytes)",
/// "PATH: cannot read: <reason>". `what` names the kind of file ("a scenario").
std::string readInputFile(const std::string& path, std::size_t max_bytes, const std::string& what);

}  // namespace igmpc
