// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>

namespace igmpc {

/// What a binary was built from, for `--version` and for telling results apart. Filled at build
/// time (cmake/igmpc_build_info.cmake), so it is that of the last build, not of the configure.
struct BuildInfo {
  std::string_view version;     ///< project(igmpc VERSION ...), "MAJOR.MINOR.PATCH".
  std::string_view commit;      ///< Full git commit of the source tree, or "unknown".
  std::string_view tree;        ///< "clean", "dirty" (tracked files differ) or "unknown".
  std::string_view build_type;  ///< CMAKE_BUILD_TYPE ("Release", "Debug", ...) or "none".
};

const BuildInfo& buildInfo();

/// The one line every binary prints for `--version`, e.g.
/// "igmpc-agent 0.2.0 (commit 581a123..., clean tree, Release build)".
std::string versionLine(std::string_view program);

}  // namespace igmpc
