// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/node_report.h"

#include "igmpc/report/text_file.h"
#include "igmpc/runtime/resource_usage.h"

namespace igmpc::runtime {
namespace {

// {"contribution": 12, ...}: topics with zero counts left out.
nlohmann::json topicCounts(const std::array<std::int64_t, runtime::kTopicCount>& counts) {
  nlohmann::json json = nlohmann::json::object();
  for (int topic = 0; topic < runtime::kTopicCount; ++topic) {
    if (counts[topic] == 0) continue;
    json[std::string(runtime::topicShortName(static_cast<runtime::Topic>(topic)))] = counts[topic];
  }
  return json;
}

// {"contribution": {"non_finite": 1, ...}, ...}: topics and reasons with zero counts left out.
nlohmann::json dropCounts(const runtime::DropCounters& drops) {
  nlohmann::json json = nlohmann::json::object();
  for (int topic = 0; topic < runtime::kTopicCount; ++topic) {
    for (int reason = 0; reason < runtime::kDropReasonCount; ++reason) {
      const std::int64_t count =
          drops.count(static_cast<runtime::Topic>(topic), static_cast<runtime::DropReason>(reason));
      if (count == 0) continue;
      json[std::string(runtime::topicShortName(static_cast<runtime::Topic>(topic)))]
          [std::string(runtime::dropReasonName(static_cast<runtime::DropReason>(reason)))] = count;
    }
  }
  return json;
}

}  // namespace

void NodeReport::finish(runtime::NodeEndpoint& endpoint, const runtime::PeerTable& peers,
                        std::chrono::milliseconds completed_flush) {
  endpoint.transport().flush(completed ? completed_flush : std::chrono::milliseconds(500));
  rival_processes = peers.rivals();
  counts = endpoint.counts();
  drops = endpoint.drops();
}

nlohmann::json nodeReportJson(const NodeReport& report) {
  nlohmann::json json;
  json["steps_done"] = report.steps_done;
  json["completed"] = report.completed;
  json["stopped"] = report.stopped;
  const ResourceUsage usage = resourceUsage();
  json["peak_rss_kib"] = usage.peak_rss_kib;
  json["cpu_seconds"] = {{"user", usage.user_cpu_seconds}, {"system", usage.system_cpu_seconds}};
  json["mission_cpu_seconds"] = report.mission_cpu_seconds;
  json["rival_processes"] = report.rival_processes;
  json["messages"] = {{"published", topicCounts(report.counts.published)},
                      {"received", topicCounts(report.counts.received)},
                      {"participants_dropped", report.counts.discovery.participants_dropped},
                      {"stall_rejoins", report.counts.discovery.stall_rejoins},
                      {"republished", report.counts.discovery.republished}};
  json["drops"] = dropCounts(report.drops);
  return json;
}

void writeReportJson(const std::string& path, const nlohmann::json& json) {
  writeTextFile(path, json.dump(2) + "\n");
}

}  // namespace igmpc::runtime
