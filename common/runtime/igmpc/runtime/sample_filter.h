// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>

#include "igmpc/core/ids.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::runtime {

/// True if every sample of `topic` names one robot (its `robot` field on the wire): poses,
/// camera observations, contributions, detections, step reports, plans, commands, heartbeats
/// and the SPLAM topics. The step clock and the fused estimate name none.
bool topicNamesRobots(Topic topic);

/// The robot `sample` names; none for a sample of a topic that names none, and for the
/// heartbeats of the simulator and the coordinator.
std::optional<RobotId> robotOf(const Sample& sample);

/// Which samples of a topic a subscription takes: all of them, or only those of one robot, so
/// that a process receives what it uses (an agent its own poses, observations and plans) and the
/// samples received per step grow linearly with the team, not with its square (docs/runtime.md,
/// "Scale"). FastDdsTransport turns it into a content-filtered topic.
struct SampleFilter {
  /// Only this robot's samples; none: every sample.
  std::optional<RobotId> robot;

  bool acceptsEverything() const { return !robot; }
  /// True if `sample` passes.
  bool accepts(const Sample& sample) const { return !robot || robotOf(sample) == robot; }
};

/// The filter of one robot's samples.
inline SampleFilter onlyRobot(RobotId robot) { return SampleFilter{robot}; }

/// A topic and which of its samples to take (NodeLifecycle::start); a bare topic takes all.
struct TopicSubscription {
  TopicSubscription(Topic topic) : topic(topic) {}  // NOLINT: a topic is a subscription to all
  TopicSubscription(Topic topic, SampleFilter filter) : topic(topic), filter(filter) {}

  Topic topic;
  SampleFilter filter;
};

}  // namespace igmpc::runtime
