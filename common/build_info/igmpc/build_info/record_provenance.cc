// SPDX-License-Identifier: Apache-2.0
#include "igmpc/build_info/record_provenance.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <iterator>

#include "igmpc/build_info/build_info.h"

namespace igmpc {
namespace {

std::string startedAtUtc() {
  static const std::string started = [] {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return std::string(text);
  }();
  return started;
}

// The arguments of this process, separated by spaces (each NUL of /proc/self/cmdline).
std::string commandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\0') text.pop_back();
  for (char& c : text) {
    if (c == '\0') c = ' ';
  }
  return text;
}

}  // namespace

RecordProvenance recordProvenance(std::string scenario_path, std::string scenario_text,
                                  std::string overrides) {
  const BuildInfo& build = buildInfo();
  RecordProvenance provenance;
  provenance.igmpc_version = std::string(build.version);
  provenance.commit = std::string(build.commit);
  provenance.tree = std::string(build.tree);
  provenance.build_type = std::string(build.build_type);
  provenance.command_line = commandLine();
  provenance.started_at_utc = startedAtUtc();
  provenance.scenario_path = std::move(scenario_path);
  provenance.scenario_text = std::move(scenario_text);
  provenance.overrides = std::move(overrides);
  return provenance;
}

}  // namespace igmpc
