// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace igmpc {

/// The folders that may hold the files igmpc ships (scenarios/, fastdds_profiles.xml), in the
/// order they are searched:
///   1. $IGMPC_DATA_DIR, if set;
///   2. `<folder of the running binary>/../share/igmpc`, where `cmake --install` and the Debian
///      package put them;
///   3. the source tree the library was built from and its deploy/ folder (where
///      fastdds_profiles.xml is), so binaries of a build tree work too.
/// Folders that do not exist are left out.
std::vector<std::filesystem::path> shippedDataDirectories();

/// `path` as given if it names an existing file or folder from the working directory or is
/// absolute; else, for a relative path, the first shippedDataDirectories() entry that holds it
/// (so "scenarios/geolocation_paper.textproto" works from any folder and after install); else
/// `path` unchanged, for the caller's "cannot open" message to name.
std::string resolveShippedPath(const std::string& path);

}  // namespace igmpc
