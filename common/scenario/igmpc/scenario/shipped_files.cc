// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/shipped_files.h"

#include <cstdlib>
#include <system_error>

namespace igmpc {
namespace {

bool existsQuietly(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::exists(path, error);
}

}  // namespace

std::vector<std::filesystem::path> shippedDataDirectories() {
  std::vector<std::filesystem::path> directories;
  if (const char* variable = std::getenv("IGMPC_DATA_DIR"); variable != nullptr && *variable) {
    directories.emplace_back(variable);
  }
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    directories.push_back(binary.parent_path() / IGMPC_BINARY_TO_DATA_DIR);
  }
  directories.emplace_back(IGMPC_SOURCE_DATA_DIR);
  directories.push_back(std::filesystem::path(IGMPC_SOURCE_DATA_DIR) / "deploy");
  std::erase_if(directories,
                [](const std::filesystem::path& directory) { return !existsQuietly(directory); });
  return directories;
}

std::string resolveShippedPath(const std::string& path) {
  const std::filesystem::path given(path);
  if (path.empty() || given.is_absolute() || existsQuietly(given)) return path;
  for (const std::filesystem::path& directory : shippedDataDirectories()) {
    const std::filesystem::path candidate = directory / given;
    if (existsQuietly(candidate)) return candidate.lexically_normal().string();
  }
  return path;
}

}  // namespace igmpc
