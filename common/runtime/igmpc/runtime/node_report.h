// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>

#include "igmpc/runtime/drop_counters.h"
#include "igmpc/runtime/node_endpoint.h"
#include "igmpc/runtime/peer_table.h"

namespace igmpc::runtime {

/// What every runtime process reports at the end of its mission: the common part of
/// simulator.json, coordinator.json and agent-<id>.json (docs/reliability.md, "Reports"). Each
/// node's report adds its own fields.
struct NodeReport {
  int steps_done = 0;
  bool completed = false;  ///< The mission ran to its last step.
  bool stopped = false;    ///< Ended by SIGINT or SIGTERM.
  /// CPU time (user + system, every thread) from the first step to the end of the mission [s];
  /// -1 if it never stepped. Start-up and the wait for the peers at the end are not in it.
  double mission_cpu_seconds = -1.0;
  /// Processes ignored because another live one held their role and robot.
  int rival_processes = 0;
  runtime::MessageCounts counts;
  runtime::DropCounters drops;

  /// The end of a process's mission, written once for every node: flushes what the transport
  /// still queues (`completed_flush` after a completed mission, so the peers receive the last
  /// samples before this writer goes; 500 ms otherwise), then takes the endpoint's message and
  /// drop counts and the peers' rivals.
  void finish(runtime::NodeEndpoint& endpoint, const runtime::PeerTable& peers,
              std::chrono::milliseconds completed_flush);
};

/// The common fields as JSON (`steps_done`, `completed`, `stopped`, `peak_rss_kib`,
/// `cpu_seconds` {`user`, `system`} of the whole process, `mission_cpu_seconds`,
/// `rival_processes`, `messages`, `drops`), from the counters'
/// values; a node's writer adds its own fields and writes it with writeReportJson.
nlohmann::json nodeReportJson(const NodeReport& report);

/// Writes a report atomically (writeTextFile), indented by 2.
void writeReportJson(const std::string& path, const nlohmann::json& json);

}  // namespace igmpc::runtime
