// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

namespace igmpc {

/// Where a run record came from, set by the program that writes it (`igmpc run`, the
/// coordinator, the SPLAM agent; recordProvenance in igmpc/build_info/record_provenance.h):
/// enough to rebuild its report and to tell results of two builds apart. Empty in a record made
/// by the library alone.
struct RecordProvenance {
  std::string igmpc_version;   ///< "MAJOR.MINOR.PATCH".
  std::string commit;          ///< The git commit of the build, or "unknown".
  std::string tree;            ///< "clean", "dirty" or "unknown".
  std::string build_type;      ///< "Release", ...
  std::string command_line;    ///< The program and its arguments, separated by spaces.
  std::string started_at_utc;  ///< When the program started, ISO 8601 ("2026-12-25T03:40:00Z").
  std::string scenario_path;   ///< The scenario file, as resolved.
  std::string scenario_text;   ///< Its whole text.
  /// The override flags given (scenario_overrides.h, overridesText): "name=value" lines.
  std::string overrides;

  /// True if no program set it (no version and no scenario text).
  bool empty() const { return igmpc_version.empty() && scenario_text.empty(); }
};

}  // namespace igmpc
