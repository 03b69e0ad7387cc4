// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>

namespace igmpc {

/// Writes `text` to `path` atomically: into a temporary file beside it, flushed, then renamed
/// over `path`, so a reader never sees half a report. Creates missing parent directories.
/// Throws std::runtime_error "PATH: cannot write: REASON" (or "cannot create its folder",
/// "cannot rename the temporary file into place") on any I/O failure; the temporary is removed.
/// The one writer of every file igmpc writes whole (run.json, reports, the processes' JSON,
/// bench and stress output); logs, journals and results.csv are appended instead.
void writeTextFile(const std::string& path, std::string_view text);

}  // namespace igmpc
