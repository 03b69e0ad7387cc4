// SPDX-License-Identifier: Apache-2.0
#pragma once

// The one logging header of igmpc (as Drake's text_logging.h): every binary and adapter logs
// through igmpc::log(); library code never writes to stdout.
#include <spdlog/spdlog.h>

#include <string>

namespace igmpc {

/// The process-wide logger (spdlog's default logger, writing to stderr).
spdlog::logger* log();

/// Sets the level from a name ("trace", "debug", "info", "warn", "error", "off"); throws
/// std::invalid_argument for another name.
void setLogLevel(const std::string& level);

}  // namespace igmpc
