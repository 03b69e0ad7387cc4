// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

namespace igmpc::dds {

/// Writes `text` to `path` through a temporary file and a rename, so a reader never sees half
/// a file. Creates the parent folder. Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace igmpc::dds
