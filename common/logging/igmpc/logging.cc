// SPDX-License-Identifier: Apache-2.0
#include "igmpc/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <stdexcept>

namespace igmpc {

spdlog::logger* log() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto created = spdlog::stderr_color_mt("igmpc");
    created->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
    return created;
  }();
  return logger.get();
}

void setLogLevel(const std::string& level) {
  const spdlog::level::level_enum parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    throw std::invalid_argument("unknown log level '" + level +
                                "': expected trace, debug, info, warn, error or off");
  }
  log()->set_level(parsed);
}

}  // namespace igmpc
