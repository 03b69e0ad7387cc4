// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace igmpc::test_support {

/// A fresh empty folder under the system's temporary directory, named for the test and the
/// process, so tests running side by side never share one.
inline std::filesystem::path freshDirectory(const std::string& name) {
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("igmpc_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

}  // namespace igmpc::test_support
