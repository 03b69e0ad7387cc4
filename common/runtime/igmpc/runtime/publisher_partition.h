// SPDX-License-Identifier: Apache-2.0
#pragma once

// DDS partitions of a secured mission (docs/security.md). DDS-Security permissions restrict the
// topics and partitions a participant may publish in, not the keys of its samples: so each
// process writes in a partition of its own ("simulator", "coordinator", "robot-<id>"), its
// permissions allow only that one, and a reader subscribes per writer partition and drops a
// sample whose content names another publisher (agent 1 writing robot 0's contribution).

#include <string>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::runtime {

inline constexpr const char* kSimulatorPartition = "simulator";
inline constexpr const char* kCoordinatorPartition = "coordinator";

/// "robot-<id>": the partition agent `robot` publishes in.
std::string robotPartition(RobotId robot);

/// The partition of the security identity `identity` ("simulator", "coordinator" or
/// "agent-<id>", the names make-test-pki.sh gives). Throws InvalidArgument for another name.
std::string identityPartition(const std::string& identity);

/// The partition the one process entitled to publish `sample` writes in: the simulator's for
/// ground truth, the coordinator's for plans and fused estimates, robot-<id> for what agent
/// <id> sends (its contributions, detections, step reports, commands and heartbeats).
std::string publisherPartition(const Sample& sample);

/// The partitions whose writers may publish `topic` in a mission of `robots`, in a fixed order.
std::vector<std::string> writerPartitions(Topic topic, const std::vector<RobotId>& robots);

}  // namespace igmpc::runtime
