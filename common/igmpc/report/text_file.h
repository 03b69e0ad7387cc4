// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>

namespace igmpc {

/// Writes `text` to `path` atomically: into a temporary file beside it, flushed, then renamed
/// over `path`, so a reader never sees half a report. Creates missing parent directories.
/// Throws std::runtime_error naming the path on any I/O failure (the temporary is removed).
void writeTextFile(const std::string& path, std::string_view text);

}  // namespace igmpc
