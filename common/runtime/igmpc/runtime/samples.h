// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/core/wire_limits.h"
#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/estimation/information_filter.h"
#include "igmpc/estimation/slam_belief.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/sensors/bearing_elevation_camera.h"
#include "igmpc/sensors/range_bearing_sensor.h"

namespace igmpc::runtime {

/// The topics of the distributed runtime (docs/runtime.md lists each with its QoS). The order is
/// the order of the alternatives of `Sample`.
enum class Topic {
  kStepClock,
  kUavPose,
  kCameraObservations,
  kContribution,
  kDetection,
  kStepReport,
  kFusedEstimate,
  kPlan,
  kCommand,
  kHeartbeat,
  kPlanarPoseTruth,
  kRangeBearingObservations,
  kUnicycleCommand,
};
inline constexpr int kTopicCount = 13;

/// The DDS topic name, for example "igmpc/contribution"; also the name of its QoS profiles in
/// deploy/fastdds_profiles.xml.
std::string_view topicName(Topic topic);
/// A short name for logs and counters, for example "contribution".
std::string_view topicShortName(Topic topic);

/// Bounds of the wire types (idl/igmpc.idl): larger samples cannot be written.
using wire::kMaxNameLength;
using wire::kMaxPlanSteps;
using wire::kMaxTargets;

/// The simulator's step clock: poses and observations of `step` have been published.
struct StepClockSample {
  int step = 0;
  int steps = 0;  ///< Mission length T.
  bool finished = false;
  bool real_time = false;
};

/// GPS pose of one UAV at a step (Section 2.2.2).
struct UavPoseSample {
  RobotId robot;
  int step = 0;
  UavPose pose;
};

/// Every camera measurement of one UAV at a step, in target order (each carries robot and step).
struct CameraObservationsSample {
  RobotId robot;
  int step = 0;
  std::vector<CameraObservation> observations;
};

/// One robot's contribution about one target (eqs. 16-17) with its per-robot sequence number.
struct ContributionSample {
  std::int64_t sequence_number = 0;
  InformationContribution contribution;
};

/// A measurement of a target the fused belief does not hold yet, with its sequence number (the
/// same per-robot numbering as contributions) and the observing UAV's pose at the step: all the
/// fusion centre needs to initialise the target, even long after the step.
struct DetectionSample {
  std::int64_t sequence_number = 0;
  CameraObservation observation;
  UavPose pose;
};

/// An agent's contributions and detections of `step` are the sequence numbers [first, end).
struct StepReportSample {
  RobotId robot;
  int step = 0;
  std::int64_t first_sequence_number = 0;
  std::int64_t end_sequence_number = 0;
};

/// The fused belief after the update of `step` (eq. 15).
struct FusedEstimateSample {
  int step = 0;
  GeolocationBelief belief;
  bool standby = false;  ///< Sent by the standby coordinator.
};

/// One robot's rolls of the joint plan made at `step` [rad], for steps step, step + 1, ...
struct PlanSample {
  RobotId robot;
  int step = 0;
  std::vector<double> rolls;
  bool standby = false;  ///< Sent by the standby coordinator.
};

/// The roll an agent commands for the step `step` -> `step + 1` [rad].
struct CommandSample {
  RobotId robot;
  int step = 0;
  double roll = 0.0;
  bool fallback = false;  ///< True if the agent's own greedy plan chose it.
};

/// kViewer: igmpc-viewer --announce, which writes only its heartbeat (a simulator started with
/// --wait-for-viewer holds step 0 until that heartbeat says the viewer hears the mission).
/// kStandbyCoordinator: igmpc-coordinator --standby, a second fusion centre and planner
/// (docs/reliability.md, "A standby coordinator").
enum class Role { kSimulator, kAgent, kCoordinator, kViewer, kStandbyCoordinator };
enum class NodeState { kStarting, kRunning, kFinished, kStopping };
std::string_view roleName(Role role);
std::string_view nodeStateName(NodeState state);

/// Liveness and progress of one process.
struct HeartbeatSample {
  Role role = Role::kAgent;
  /// The agent's robot; none for the simulator and the coordinator (-1 on the wire:
  /// msg_conversions.cc).
  std::optional<RobotId> robot;
  int step = 0;
  NodeState state = NodeState::kStarting;
  std::string scenario;
  /// True once the process hears every peer it needs (an agent: the simulator and the
  /// coordinator; the coordinator: the simulator and every agent). The simulator waits for it.
  bool connected = false;
  /// Drawn at random when the process starts (processInstance()): two processes claiming one
  /// role and robot (a second agent for a robot) have different instances.
  std::uint64_t instance = 0;
  /// A coordinator's (either): the step it joined the mission at (0 from the start, later after
  /// a restart), -1 until it has (while it rebuilds). Agents follow the live coordinator that
  /// joined first, the primary before the standby on a tie (CoordinatorChoice).
  int joined_at_step = -1;
};

/// True pose of the SPLAM robot (for the run record only).
struct PlanarPoseTruthSample {
  RobotId robot;
  int step = 0;
  PlanarPose pose = PlanarPose::Zero();
};

/// Every range-bearing measurement of the SPLAM robot at a step, in feature order.
struct RangeBearingObservationsSample {
  RobotId robot;
  int step = 0;
  std::vector<RangeBearingObservation> observations;
};

/// The unicycle control an agent commands for the step `step` -> `step + 1`.
struct UnicycleCommandSample {
  RobotId robot;
  int step = 0;
  UnicycleControl control;
};

/// Any sample; the alternative's index is its Topic.
using Sample =
    std::variant<StepClockSample, UavPoseSample, CameraObservationsSample, ContributionSample,
                 DetectionSample, StepReportSample, FusedEstimateSample, PlanSample, CommandSample,
                 HeartbeatSample, PlanarPoseTruthSample, RangeBearingObservationsSample,
                 UnicycleCommandSample>;
static_assert(std::variant_size_v<Sample> == kTopicCount);

inline Topic topicOf(const Sample& sample) { return static_cast<Topic>(sample.index()); }

}  // namespace igmpc::runtime
