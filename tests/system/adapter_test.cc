// SPDX-License-Identifier: Apache-2.0
// The Fast DDS adapter (igmpc::dds): validation, exactly-once bookkeeping, the in-process
// transport, and the Fast DDS transport inside one process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "igmpc/core/error.h"
#include "igmpc/dds/fastdds_transport.h"
#include "igmpc/dds/fault_injector.h"
#include "igmpc/runtime/contribution_ledger.h"
#include "igmpc/runtime/in_process_transport.h"
#include "igmpc/runtime/mission_identity.h"
#include "igmpc/runtime/node_report.h"
#include "igmpc/runtime/peer_table.h"
#include "igmpc/runtime/publisher_partition.h"
#include "igmpc/runtime/sample_validator.h"
#include "igmpc/runtime/startup_rejoin.h"
#include "test_domain.h"

namespace igmpc::dds {
namespace {

using namespace runtime;  // NOLINT: the adapter is tested with the runtime types it carries

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MissionIds twoRobotsThreeTargets() {
  return {{RobotId(0), RobotId(1)}, {TargetId(0), TargetId(1), TargetId(2)}, 10};
}

ContributionSample goodContribution() {
  ContributionSample sample;
  sample.sequence_number = firstSequenceNumber(4) + 3;
  sample.contribution.robot = RobotId(1);
  sample.contribution.target = TargetId(2);
  sample.contribution.step = 4;
  sample.contribution.information << 2.0, 0.5, 0.0, 0.5, 3.0, 0.1, 0.0, 0.1, 1.0;
  sample.contribution.information_vector << 1.0, -2.0, 0.25;
  return sample;
}

std::optional<DropReason> reasonOf(const SampleValidator& validator, const Sample& sample) {
  const std::optional<InvalidSample> invalid = validator.check(sample);
  if (!invalid) return std::nullopt;
  return invalid->reason();
}

TEST(SampleValidator, AcceptsAWellFormedContribution) {
  const SampleValidator validator(twoRobotsThreeTargets());
  EXPECT_FALSE(validator.check(goodContribution()).has_value());
}

TEST(SampleValidator, RejectsNonFiniteNumbers) {
  const SampleValidator validator(twoRobotsThreeTargets());
  ContributionSample sample = goodContribution();
  sample.contribution.information_vector(1) = kNaN;
  EXPECT_EQ(reasonOf(validator, sample), DropReason::kNonFinite);
  UavPoseSample pose{RobotId(0), 1, {}};
  pose.pose.heading = std::numeric_limits<double>::infinity();
  EXPECT_EQ(reasonOf(validator, pose), DropReason::kNonFinite);
}

TEST(SampleValidator, RejectsUnknownRobotsAndTargets) {
  const SampleValidator validator(twoRobotsThreeTargets());
  ContributionSample robot = goodContribution();
  robot.contribution.robot = RobotId(7);
  EXPECT_EQ(reasonOf(validator, robot), DropReason::kUnknownId);
  ContributionSample target = goodContribution();
  target.contribution.target = TargetId(99);
  EXPECT_EQ(reasonOf(validator, target), DropReason::kUnknownId);
  EXPECT_EQ(reasonOf(validator, CommandSample{RobotId(5), 0, 0.1, false}), DropReason::kUnknownId);
}

TEST(SampleValidator, RejectsStepsOlderThanExpectedOrBeyondTheMission) {
  SampleValidator validator(twoRobotsThreeTargets());
  validator.setOldestStep(Topic::kContribution, 5);
  EXPECT_EQ(reasonOf(validator, goodContribution()), DropReason::kStaleStep);  // step 4
  ContributionSample late = goodContribution();
  late.contribution.step = 11;  // T = 10
  EXPECT_EQ(reasonOf(validator, late), DropReason::kStaleStep);
  // Other topics keep their own limit.
  EXPECT_FALSE(validator.check(UavPoseSample{RobotId(0), 4, {}}).has_value());
}

TEST(SampleValidator, RejectsMoreObservationsThanTargetsAndRepeatedTargets) {
  const SampleValidator validator(twoRobotsThreeTargets());
  CameraObservationsSample sample{RobotId(0), 2, {}};
  for (int i = 0; i < 4; ++i)
    sample.observations.push_back({2, RobotId(0), TargetId(i % 3), Eigen::Vector2d::Zero()});
  EXPECT_EQ(reasonOf(validator, sample), DropReason::kWrongSize);
  sample.observations.resize(2);
  sample.observations[1].target = sample.observations[0].target;
  EXPECT_EQ(reasonOf(validator, sample), DropReason::kInconsistent);
}

TEST(SampleValidator, RejectsAnAsymmetricInformationMatrix) {
  const SampleValidator validator(twoRobotsThreeTargets());
  ContributionSample sample = goodContribution();
  sample.contribution.information(0, 1) = 5.0;
  EXPECT_EQ(reasonOf(validator, sample), DropReason::kInconsistent);
}

TEST(SampleValidator, ChecksStepReportsAndSequenceNumbersAgainstTheirStep) {
  const SampleValidator validator(twoRobotsThreeTargets());
  const std::int64_t first = firstSequenceNumber(4);
  EXPECT_EQ(validator.check(StepReportSample{RobotId(0), 4, first, first + 3}), std::nullopt);
  EXPECT_EQ(reasonOf(validator, StepReportSample{RobotId(0), 4, first + 1, first + 3}),
            DropReason::kInconsistent);
  EXPECT_EQ(reasonOf(validator, StepReportSample{RobotId(0), 4, first, first + 4}),
            DropReason::kInconsistent);  // more than one sample per target
  // Extreme numbers off the wire (found by the sample fuzzer: the difference overflowed).
  EXPECT_EQ(reasonOf(validator, StepReportSample{RobotId(0), 4, first,
                                                 std::numeric_limits<std::int64_t>::min()}),
            DropReason::kInconsistent);
  EXPECT_EQ(reasonOf(validator, StepReportSample{RobotId(0), 4,
                                                 std::numeric_limits<std::int64_t>::min(), first}),
            DropReason::kInconsistent);
  ContributionSample other_step = goodContribution();
  other_step.sequence_number = firstSequenceNumber(5);
  EXPECT_EQ(reasonOf(validator, other_step), DropReason::kInconsistent);
}

TEST(SampleValidator, AcceptCountsTheReason) {
  const SampleValidator validator(twoRobotsThreeTargets());
  DropCounters drops;
  ContributionSample sample = goodContribution();
  sample.contribution.information(2, 2) = kNaN;
  EXPECT_FALSE(validator.accept(sample, drops));
  EXPECT_TRUE(validator.accept(goodContribution(), drops));
  EXPECT_EQ(drops.count(Topic::kContribution, DropReason::kNonFinite), 1);
  EXPECT_EQ(drops.totalInvalid(), 1);
  // As a process's report says it (runtime::nodeReportJson): by topic and reason, zeros left out.
  runtime::NodeReport report;
  report.drops = drops;
  EXPECT_EQ(runtime::nodeReportJson(report).at("drops").dump(),
            R"({"contribution":{"non_finite":1}})");
}

TEST(ContributionLedger, AdmitsEachSequenceNumberOnce) {
  ContributionLedger ledger;
  EXPECT_TRUE(ledger.admit(RobotId(0), 0));
  EXPECT_FALSE(ledger.admit(RobotId(0), 0));
  EXPECT_TRUE(ledger.admit(RobotId(1), 0));  // Numbers are per robot.
  EXPECT_EQ(ledger.duplicates(), 1);
}

TEST(ContributionLedger, StepIsCompleteOnlyWithItsReportAndEveryNumber) {
  ContributionLedger ledger;
  ledger.admit(RobotId(0), 0);
  EXPECT_FALSE(ledger.complete(RobotId(0), 1));  // No report yet.
  ledger.report({RobotId(0), 1, 0, 2});
  EXPECT_FALSE(ledger.complete(RobotId(0), 1));
  EXPECT_EQ(ledger.missing(RobotId(0), 1), std::vector<std::int64_t>{1});
  ledger.admit(RobotId(0), 1);
  EXPECT_TRUE(ledger.complete(RobotId(0), 1));
  ledger.report({RobotId(0), 2, 2, 2});  // A step with nothing to say is complete at once.
  EXPECT_TRUE(ledger.complete(RobotId(0), 2));
}

TEST(ContributionLedger, ASecondReportOfAStepChangesNothing) {
  ContributionLedger ledger;
  EXPECT_TRUE(ledger.report({RobotId(0), 1, firstSequenceNumber(1), firstSequenceNumber(1) + 2}));
  EXPECT_FALSE(ledger.report({RobotId(0), 1, firstSequenceNumber(1), firstSequenceNumber(1) + 5}));
  EXPECT_EQ(ledger.missing(RobotId(0), 1).size(), 2u);
}

TEST(ContributionLedger, ALaterReportTellsASkippedStep) {
  ContributionLedger ledger;
  ledger.report({RobotId(0), 3, firstSequenceNumber(3), firstSequenceNumber(3)});
  EXPECT_TRUE(ledger.reportedAfter(RobotId(0), 2));
  EXPECT_FALSE(ledger.reportedAfter(RobotId(0), 3));
  EXPECT_FALSE(ledger.reportedAfter(RobotId(1), 2));
}

TEST(ContributionLedger, NumbersDependOnlyOnStepAndOrder) {
  // A restarted agent numbers step 7 as its first incarnation did: the repeat is a duplicate.
  ContributionLedger ledger;
  EXPECT_TRUE(ledger.admit(RobotId(0), firstSequenceNumber(7)));
  EXPECT_FALSE(ledger.admit(RobotId(0), firstSequenceNumber(7)));
  EXPECT_EQ(stepOfSequenceNumber(firstSequenceNumber(7) + kSequenceNumbersPerStep - 1), 7);
  EXPECT_EQ(stepOfSequenceNumber(firstSequenceNumber(8)), 8);
}

TEST(PeerTable, FinishedPeerIsHeardButNotLive) {
  PeerTable peers;
  const Clock::time_point now = Clock::now();
  peers.record({Role::kAgent, RobotId(1), 3, NodeState::kRunning, "x"}, now);
  EXPECT_TRUE(peers.live(Role::kAgent, RobotId(1), now, 1.0));
  EXPECT_FALSE(peers.live(Role::kAgent, RobotId(1), now + std::chrono::seconds(2), 1.0));
  peers.record({Role::kAgent, RobotId(1), 4, NodeState::kFinished, "x"}, now);
  EXPECT_FALSE(peers.live(Role::kAgent, RobotId(1), now, 1.0));
  EXPECT_TRUE(peers.heardWithin(Role::kAgent, RobotId(1), now, 1.0));
  EXPECT_FALSE(peers.seen(Role::kCoordinator));
}

TEST(PeerTable, TheSimulatorIsGoneWhenNeverHeardSilentOrStoppingButNotWhenFinished) {
  PeerTable peers;
  const Clock::time_point now = Clock::now();
  EXPECT_FALSE(peers.simulatorGone(now, 60.0));  // not heard yet, but just joined
  EXPECT_TRUE(peers.simulatorGone(now - std::chrono::seconds(61), 60.0));
  peers.record({Role::kSimulator, std::nullopt, 5, NodeState::kFinished, "x"}, Clock::now());
  EXPECT_FALSE(peers.simulatorGone(now - std::chrono::seconds(61), 60.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(peers.simulatorGone(now, 1e-3));  // heard, then silent longer than the timeout
  peers.record({Role::kSimulator, std::nullopt, 5, NodeState::kStopping, "x"}, Clock::now());
  EXPECT_TRUE(peers.simulatorGone(now, 60.0));
}

TEST(PeerTable, ConnectedIsWhatThePeersLastHeartbeatSaid) {
  PeerTable peers;
  const Clock::time_point now = Clock::now();
  EXPECT_FALSE(peers.connected(Role::kCoordinator));
  HeartbeatSample heartbeat{Role::kCoordinator, std::nullopt, 0, NodeState::kRunning, "x"};
  peers.record(heartbeat, now);
  EXPECT_TRUE(peers.seen(Role::kCoordinator));
  EXPECT_FALSE(peers.connected(Role::kCoordinator));
  heartbeat.connected = true;
  peers.record(heartbeat, now);
  EXPECT_TRUE(peers.connected(Role::kCoordinator));
  EXPECT_FALSE(peers.connected(Role::kAgent, RobotId(0)));
}

TEST(PeerTable, ASecondLiveInstanceOfOneRobotIsARivalUntilTheFirstFallsSilent) {
  PeerTable peers(1.0);
  const Clock::time_point now = Clock::now();
  HeartbeatSample first{Role::kAgent, RobotId(1), 3, NodeState::kRunning, "x"};
  first.instance = 11;
  HeartbeatSample second = first;
  second.instance = 22;
  second.step = 9;
  EXPECT_EQ(peers.record(first, now), HeartbeatClaim::kAccepted);
  EXPECT_EQ(peers.record(second, now), HeartbeatClaim::kNewRival);
  EXPECT_EQ(peers.record(second, now + std::chrono::milliseconds(500)), HeartbeatClaim::kRival);
  EXPECT_EQ(peers.rivals(), 1);
  // The rival's heartbeats changed nothing: still the first one's step.
  EXPECT_TRUE(peers.live(Role::kAgent, RobotId(1), now, 1.0));
  // A restart: the first instance went silent past the timeout, so a new one takes its place.
  const Clock::time_point later = now + std::chrono::seconds(2);
  EXPECT_FALSE(peers.live(Role::kAgent, RobotId(1), later, 1.0));
  EXPECT_EQ(peers.record(second, later), HeartbeatClaim::kAccepted);
  EXPECT_TRUE(peers.live(Role::kAgent, RobotId(1), later, 1.0));
  // A stopping process no longer holds its robot either.
  HeartbeatSample stopping = second;
  stopping.state = NodeState::kStopping;
  EXPECT_EQ(peers.record(stopping, later), HeartbeatClaim::kAccepted);
  EXPECT_EQ(peers.record(first, later), HeartbeatClaim::kAccepted);
}

TEST(MissionTag, DependsOnTheScenarioTheOverridesAndTheRunId) {
  const std::uint64_t tag = missionTag("name: \"a\"", "seed=7\n", "run-1");
  EXPECT_EQ(tag, missionTag("name: \"a\"", "seed=7\n", "run-1"));
  EXPECT_NE(tag, missionTag("name: \"b\"", "seed=7\n", "run-1"));
  EXPECT_NE(tag, missionTag("name: \"a\"", "seed=8\n", "run-1"));
  EXPECT_NE(tag, missionTag("name: \"a\"", "seed=7\n", "run-2"));
  // Where one part ends and the next begins is part of the digest.
  EXPECT_NE(missionTag("ab", "c", ""), missionTag("a", "bc", ""));
  EXPECT_EQ(processInstance(), processInstance());
}

/// Counts rejoin() calls; everything else is an in-process transport's.
class RejoinCounter final : public Transport {
 public:
  void advertise(Topic topic) override { inner_.advertise(topic); }
  void publish(const Sample& sample) override { inner_.publish(sample); }
  SubscriptionId subscribe(Topic topic, SampleHandler handler) override {
    return inner_.subscribe(topic, std::move(handler));
  }
  void unsubscribe(SubscriptionId subscription) override { inner_.unsubscribe(subscription); }
  bool flush(std::chrono::milliseconds timeout) override { return inner_.flush(timeout); }
  const DropCounters& drops() const override { return inner_.drops(); }
  void rejoin() override { ++rejoins; }
  int rejoins = 0;

 private:
  InProcessTransport inner_;
};

TEST(StartupRejoin, RejoinsOnlyWhileAPeerIsMissingAfterItsDelayAndAtMostItsLimit) {
  RejoinCounter transport;
  StartupRejoin rejoin(transport, 0.05, 2);
  EXPECT_FALSE(rejoin.check(false, "test"));  // not yet due
  std::this_thread::sleep_for(std::chrono::milliseconds(70));
  EXPECT_FALSE(rejoin.check(true, "test"));  // everyone heard: never
  EXPECT_TRUE(rejoin.check(false, "test"));
  EXPECT_FALSE(rejoin.check(false, "test"));  // due again only a delay after the last rejoin
  std::this_thread::sleep_for(std::chrono::milliseconds(70));
  EXPECT_TRUE(rejoin.check(false, "test"));
  std::this_thread::sleep_for(std::chrono::milliseconds(70));
  EXPECT_FALSE(rejoin.check(false, "test"));  // the limit
  EXPECT_EQ(transport.rejoins, 2);
  EXPECT_EQ(rejoin.rejoins(), 2);
  StartupRejoin never(transport, 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(never.check(false, "test"));
}

TEST(InProcessTransport, ReplaysHistoryToALateSubscriber) {
  InProcessTransport transport;
  transport.publish(StepClockSample{0, 5, false, false});
  transport.publish(StepClockSample{1, 5, false, false});
  std::vector<int> steps;
  transport.subscribe(Topic::kStepClock, [&](const Sample& sample) {
    steps.push_back(std::get<StepClockSample>(sample).step);
  });
  transport.publish(StepClockSample{2, 5, false, false});
  EXPECT_EQ(steps, (std::vector<int>{0, 1, 2}));
}

TEST(InProcessTransport, HandlerExceptionIsCaughtAndCounted) {
  InProcessTransport transport;
  int delivered = 0;
  transport.subscribe(Topic::kCommand, [](const Sample&) { throw std::runtime_error("boom"); });
  transport.subscribe(Topic::kCommand, [&](const Sample&) { ++delivered; });
  EXPECT_NO_THROW(transport.publish(CommandSample{RobotId(0), 0, 0.1, false}));
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(transport.drops().count(Topic::kCommand, DropReason::kHandlerError), 1);
}

// --- Fast DDS inside one process (one participant talking to itself) -------------------------

FastDdsOptions loopbackOptions() {
  FastDdsOptions options;
  options.domain_id = test::testDomain();
  options.profiles_file = IGMPC_SOURCE_DIR "/deploy/fastdds_profiles.xml";
  options.participant_name = "igmpc-adapter-test";
  return options;
}

/// Collects samples of one topic from transport threads.
class Collector {
 public:
  SampleHandler handler() {
    return [this](const Sample& sample) {
      const std::lock_guard lock(mutex_);
      samples_.push_back(sample);
    };
  }
  bool waitFor(std::size_t count) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < until) {
      {
        const std::lock_guard lock(mutex_);
        if (samples_.size() >= count) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  std::vector<Sample> samples() {
    const std::lock_guard lock(mutex_);
    return samples_;
  }

 private:
  std::mutex mutex_;
  std::vector<Sample> samples_;
};

TEST(FastDdsTransport, HeartbeatCarriesWhetherItsSenderIsConnected) {
  FastDdsTransport transport(loopbackOptions());
  Collector heartbeats;
  transport.subscribe(Topic::kHeartbeat, heartbeats.handler());
  HeartbeatSample heartbeat{Role::kAgent, RobotId(1), 0, NodeState::kStarting, "s"};
  heartbeat.connected = true;
  // Best effort, and the reader may not be matched yet: send until one arrives.
  for (int attempt = 0; attempt < 100 && heartbeats.samples().empty(); ++attempt) {
    transport.publish(heartbeat);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_FALSE(heartbeats.samples().empty());
  const auto received = std::get<HeartbeatSample>(heartbeats.samples().front());
  EXPECT_TRUE(received.connected);
  EXPECT_EQ(received.robot, RobotId(1));
}

TEST(FastDdsTransport, AHeartbeatWithoutARobotCrossesTheWireWithoutOne) {
  FastDdsTransport transport(loopbackOptions());
  Collector heartbeats;
  transport.subscribe(Topic::kHeartbeat, heartbeats.handler());
  const HeartbeatSample coordinator{Role::kCoordinator, std::nullopt, 2, NodeState::kRunning, "s"};
  const HeartbeatSample agent{Role::kAgent, RobotId(0), 2, NodeState::kRunning, "s"};
  for (int attempt = 0; attempt < 100 && heartbeats.samples().size() < 2; ++attempt) {
    transport.publish(coordinator);
    transport.publish(agent);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  bool coordinator_arrived = false, agent_arrived = false;
  for (const Sample& sample : heartbeats.samples()) {
    const auto& received = std::get<HeartbeatSample>(sample);
    if (received.role == Role::kCoordinator) {
      coordinator_arrived = true;
      EXPECT_FALSE(received.robot.has_value());
    } else {
      agent_arrived = true;
      EXPECT_EQ(received.robot, RobotId(0));  // robot 0 is a robot, not "none"
    }
  }
  EXPECT_TRUE(coordinator_arrived);
  EXPECT_TRUE(agent_arrived);
}

TEST(FastDdsTransport, LoopbackCarriesEveryNumberExactly) {
  FastDdsTransport transport(loopbackOptions());
  Collector contributions, estimates, observations, plans;
  transport.subscribe(Topic::kContribution, contributions.handler());
  transport.subscribe(Topic::kFusedEstimate, estimates.handler());
  transport.subscribe(Topic::kCameraObservations, observations.handler());
  transport.subscribe(Topic::kPlan, plans.handler());

  const ContributionSample contribution = goodContribution();
  TargetBelief target;
  target.id = TargetId(2);
  target.estimate << 1.0 / 3.0, -2e-17, 123456.789;
  target.information << 4.0, 0.1, 0.2, 0.1, 5.0, 0.3, 0.2, 0.3, 6.0;
  const FusedEstimateSample estimate{7, GeolocationBelief({target})};
  CameraObservationsSample camera{RobotId(1), 3, {}};
  camera.observations.push_back({3, RobotId(1), TargetId(0), {0.1 / 3.0, -1.0 / 7.0}});
  const PlanSample plan{RobotId(0), 2, {0.5235987755982988, 0.0, -0.5235987755982988}};
  transport.publish(contribution);
  transport.publish(estimate);
  transport.publish(camera);
  transport.publish(plan);
  ASSERT_TRUE(contributions.waitFor(1) && estimates.waitFor(1) && observations.waitFor(1) &&
              plans.waitFor(1));

  // Copies: samples() returns a snapshot by value.
  const auto received = std::get<ContributionSample>(contributions.samples().front());
  EXPECT_EQ(received.sequence_number, contribution.sequence_number);
  EXPECT_EQ(received.contribution.robot, contribution.contribution.robot);
  EXPECT_EQ(received.contribution.target, contribution.contribution.target);
  EXPECT_EQ(received.contribution.step, contribution.contribution.step);
  EXPECT_EQ(received.contribution.information, contribution.contribution.information);
  EXPECT_EQ(received.contribution.information_vector, contribution.contribution.information_vector);
  const auto belief = std::get<FusedEstimateSample>(estimates.samples().front());
  EXPECT_EQ(belief.step, 7);
  ASSERT_EQ(belief.belief.size(), 1u);
  EXPECT_EQ(belief.belief.targets().front().estimate, target.estimate);
  EXPECT_EQ(belief.belief.targets().front().information, target.information);
  const auto seen = std::get<CameraObservationsSample>(observations.samples().front());
  ASSERT_EQ(seen.observations.size(), 1u);
  EXPECT_EQ(seen.observations.front().measurement, camera.observations.front().measurement);
  EXPECT_EQ(seen.observations.front().robot, RobotId(1));
  EXPECT_EQ(seen.observations.front().step, 3);
  EXPECT_EQ(std::get<PlanSample>(plans.samples().front()).rolls, plan.rolls);
  EXPECT_EQ(transport.drops().totalInvalid(), 0);
}

TEST(FastDdsTransport, WrongSizedContributionIsDroppedAndCountedNotDelivered) {
  const FastDdsOptions options = loopbackOptions();
  FastDdsTransport transport(options);
  Collector delivered;
  transport.subscribe(Topic::kContribution, delivered.handler());
  FaultInjector injector(options);
  ASSERT_TRUE(injector.waitForReaders(1, std::chrono::seconds(10)));
  injector.publishContributionWithInformationSize(goodContribution(), 8);
  injector.publishContribution(goodContribution());
  ASSERT_TRUE(delivered.waitFor(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(delivered.samples().size(), 1u);
  EXPECT_EQ(transport.drops().count(Topic::kContribution, DropReason::kWrongSize), 1);
}

TEST(FastDdsTransport, SamplesOfAnotherMissionOnTheDomainAreCountedNotDelivered) {
  FastDdsOptions options = loopbackOptions();
  options.mission = 0x1111;
  FastDdsTransport transport(options);
  Collector delivered;
  transport.subscribe(Topic::kContribution, delivered.handler());
  FastDdsOptions foreign = options;
  foreign.mission = 0x2222;
  FaultInjector other_mission(foreign);
  FaultInjector same_mission(options);
  ASSERT_TRUE(other_mission.waitForReaders(1, std::chrono::seconds(10)));
  ASSERT_TRUE(same_mission.waitForReaders(1, std::chrono::seconds(10)));
  other_mission.publishContribution(goodContribution());
  other_mission.publishContribution(goodContribution());
  same_mission.publishContribution(goodContribution());
  ASSERT_TRUE(delivered.waitFor(1));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (transport.drops().count(Topic::kContribution, DropReason::kForeignMission) < 2 &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(transport.drops().count(Topic::kContribution, DropReason::kForeignMission), 2);
  EXPECT_EQ(delivered.samples().size(), 1u);
  // Someone else's samples, not bad ones.
  EXPECT_EQ(transport.drops().totalInvalid(), 0);
}

TEST(FastDdsTransport, LateSubscriberReceivesTransientLocalHistory) {
  const FastDdsOptions options = loopbackOptions();
  FaultInjector writer(options);
  ContributionSample first = goodContribution();
  ContributionSample second = goodContribution();
  second.sequence_number = 4;
  writer.publishContribution(first);
  writer.publishContribution(second);
  // Subscribed only now, in another participant: it must still receive both.
  FastDdsTransport late(options);
  Collector delivered;
  late.subscribe(Topic::kContribution, delivered.handler());
  ASSERT_TRUE(delivered.waitFor(2));
  EXPECT_EQ(std::get<ContributionSample>(delivered.samples()[1]).sequence_number, 4);
}

// A rejoin replaces the writers, whose history went with them: the new ones write the durable
// keep-all history again, so a participant that joins afterwards (a restarted coordinator
// rebuilding its belief) still reads every contribution; a keep-last topic is not written again.
TEST(FastDdsTransport, RejoinWritesTheDurableKeepAllHistoryAgain) {
  const FastDdsOptions options = loopbackOptions();
  FastDdsTransport writer(options);
  ContributionSample second = goodContribution();
  second.sequence_number = 4;
  writer.publish(goodContribution());
  writer.publish(second);
  writer.publish(PlanSample{RobotId(0), 1, {0.1}});
  writer.rejoin();
  EXPECT_EQ(writer.discoveryCounts().republished, 2);
  EXPECT_EQ(writer.discoveryCounts().stall_rejoins, 0);
  FastDdsTransport late(options);
  Collector contributions, plans;
  late.subscribe(Topic::kContribution, contributions.handler());
  late.subscribe(Topic::kPlan, plans.handler());
  ASSERT_TRUE(contributions.waitFor(2));
  EXPECT_EQ(std::get<ContributionSample>(contributions.samples()[0]).sequence_number,
            goodContribution().sequence_number);
  EXPECT_EQ(std::get<ContributionSample>(contributions.samples()[1]).sequence_number, 4);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(contributions.samples().size(), 2u);
  EXPECT_TRUE(plans.samples().empty());
}

// A robot filter reads through a content-filtered topic: a reader of robot 1's plans and poses
// gets robot 1's only, an unfiltered reader of the same process every robot's, and the filter
// survives a rejoin (new participant, new content-filtered topics). The in-process transport
// filters the same way, and a robot filter on a topic that names no robot is refused.
TEST(FastDdsTransport, ARobotFilterDeliversOnlyThatRobotsSamples) {
  const FastDdsOptions options = loopbackOptions();
  FastDdsTransport sender(options);
  FastDdsTransport receiver(options);
  Collector own_plans, own_poses, all_plans;
  receiver.subscribe(Topic::kPlan, onlyRobot(RobotId(1)), own_plans.handler());
  receiver.subscribe(Topic::kUavPose, onlyRobot(RobotId(1)), own_poses.handler());
  receiver.subscribe(Topic::kPlan, all_plans.handler());
  EXPECT_THROW(receiver.subscribe(Topic::kStepClock, onlyRobot(RobotId(1)), all_plans.handler()),
               InvalidArgument);
  sender.advertise(Topic::kPlan);
  sender.advertise(Topic::kUavPose);
  auto publishStep = [&](int step) {
    for (int robot = 0; robot < 3; ++robot) {
      sender.publish(PlanSample{RobotId(robot), step, {0.1 * robot}});
      UavPose pose;
      pose.x = robot;
      sender.publish(UavPoseSample{RobotId(robot), step, pose});
    }
  };
  // Until the readers match, samples may be lost: publish step 0 until all three plans arrive.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (all_plans.samples().size() < 3 && std::chrono::steady_clock::now() < until) {
    publishStep(0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GE(all_plans.samples().size(), 3u);
  receiver.rejoin();
  const std::size_t before = all_plans.samples().size();
  const auto again = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (all_plans.samples().size() < before + 3 && std::chrono::steady_clock::now() < again) {
    publishStep(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::set<int> robots_seen;
  for (const Sample& sample : all_plans.samples()) {
    robots_seen.insert(std::get<PlanSample>(sample).robot.value);
  }
  EXPECT_EQ(robots_seen, (std::set<int>{0, 1, 2}));
  ASSERT_FALSE(own_plans.samples().empty());
  ASSERT_FALSE(own_poses.samples().empty());
  std::set<int> own_steps;
  for (const Sample& sample : own_plans.samples()) {
    EXPECT_EQ(std::get<PlanSample>(sample).robot, RobotId(1));
    own_steps.insert(std::get<PlanSample>(sample).step);
  }
  EXPECT_TRUE(own_steps.count(1)) << "the filter is lost after the rejoin";
  for (const Sample& sample : own_poses.samples()) {
    EXPECT_EQ(std::get<UavPoseSample>(sample).robot, RobotId(1));
    EXPECT_EQ(std::get<UavPoseSample>(sample).pose.x, 1.0);
  }

  InProcessTransport local;
  Collector local_own, local_all;
  local.subscribe(Topic::kCommand, onlyRobot(RobotId(2)), local_own.handler());
  local.subscribe(Topic::kCommand, local_all.handler());
  for (int robot = 0; robot < 3; ++robot) local.publish(CommandSample{RobotId(robot), 0, 0.0});
  EXPECT_EQ(local_all.samples().size(), 3u);
  ASSERT_EQ(local_own.samples().size(), 1u);
  EXPECT_EQ(std::get<CommandSample>(local_own.samples().front()).robot, RobotId(2));
  EXPECT_THROW(local.subscribe(Topic::kFusedEstimate, onlyRobot(RobotId(0)), local_all.handler()),
               InvalidArgument);
}

TEST(FastDdsTransport, RejoinedParticipantKeepsItsWritersAndSubscriptions) {
  const FastDdsOptions options = loopbackOptions();
  FastDdsTransport sender(options);
  FastDdsTransport receiver(options);
  Collector plans, reports;
  receiver.subscribe(Topic::kPlan, plans.handler());
  sender.subscribe(Topic::kStepReport, reports.handler());
  sender.advertise(Topic::kPlan);
  receiver.advertise(Topic::kStepReport);
  auto arrives = [](Collector& collector, auto step_of, int step) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < until) {
      for (const Sample& sample : collector.samples()) {
        if (step_of(sample) == step) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  };
  auto planStep = [](const Sample& sample) { return std::get<PlanSample>(sample).step; };
  auto reportStep = [](const Sample& sample) { return std::get<StepReportSample>(sample).step; };
  sender.publish(PlanSample{RobotId(0), 1, {0.1}});
  ASSERT_TRUE(arrives(plans, planStep, 1));
  // Both ends leave and join again as new participants: handlers and writers carry on.
  receiver.rejoin();
  sender.rejoin();
  sender.publish(PlanSample{RobotId(0), 2, {0.2}});
  EXPECT_TRUE(arrives(plans, planStep, 2));
  receiver.publish(StepReportSample{RobotId(1), 2, firstSequenceNumber(2), firstSequenceNumber(2)});
  EXPECT_TRUE(arrives(reports, reportStep, 2));
}

TEST(FastDdsTransport, HandlerExceptionNeverReachesTheMiddleware) {
  FastDdsTransport transport(loopbackOptions());
  Collector after;
  transport.subscribe(Topic::kCommand, [](const Sample&) { throw std::runtime_error("boom"); });
  transport.subscribe(Topic::kCommand, after.handler());
  transport.publish(CommandSample{RobotId(0), 0, 0.1, false});
  transport.publish(CommandSample{RobotId(0), 1, 0.2, false});
  ASSERT_TRUE(after.waitFor(2));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (transport.drops().count(Topic::kCommand, DropReason::kHandlerError) < 2 &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(transport.drops().count(Topic::kCommand, DropReason::kHandlerError), 2);
}

TEST(PublisherPartition, EachSampleBelongsToTheOneProcessEntitledToSendIt) {
  ContributionSample contribution = goodContribution();
  contribution.contribution.robot = RobotId(3);
  EXPECT_EQ(publisherPartition(contribution), "robot-3");
  EXPECT_EQ(publisherPartition(CommandSample{RobotId(2), 0, 0.1, false}), "robot-2");
  EXPECT_EQ(publisherPartition(
                HeartbeatSample{Role::kCoordinator, std::nullopt, 0, NodeState::kRunning, "s"}),
            "coordinator");
  EXPECT_EQ(
      publisherPartition(HeartbeatSample{Role::kAgent, RobotId(4), 0, NodeState::kRunning, "s"}),
      "robot-4");
  UavPoseSample pose;
  pose.robot = RobotId(1);
  EXPECT_EQ(publisherPartition(pose), "simulator");
  EXPECT_EQ(publisherPartition(PlanSample{RobotId(1), 0, {0.0}}), "coordinator");
  const std::vector<RobotId> robots = {RobotId(0), RobotId(5)};
  EXPECT_EQ(writerPartitions(Topic::kHeartbeat, robots),
            (std::vector<std::string>{"simulator", "coordinator", "robot-0", "robot-5"}));
  EXPECT_EQ(writerPartitions(Topic::kContribution, robots),
            (std::vector<std::string>{"robot-0", "robot-5"}));
  EXPECT_EQ(writerPartitions(Topic::kFusedEstimate, robots),
            (std::vector<std::string>{"coordinator"}));
  EXPECT_EQ(identityPartition("agent-12"), "robot-12");
  EXPECT_EQ(identityPartition("simulator"), "simulator");
  EXPECT_THROW(identityPartition("agent-x"), InvalidArgument);
  EXPECT_THROW(identityPartition("monitor"), InvalidArgument);
}

TEST(FastDdsTransport, PartitionedReaderDropsSamplesNamingAnotherPublisher) {
  // Written in robot 1's partition: a command naming robot 0 is dropped, robot 1's delivered.
  FastDdsOptions options = loopbackOptions();
  options.partition = robotPartition(RobotId(1));
  options.robots = {RobotId(0), RobotId(1)};
  FastDdsTransport transport(options);
  Collector delivered;
  transport.subscribe(Topic::kCommand, delivered.handler());
  transport.publish(CommandSample{RobotId(0), 0, 0.1, false});
  transport.publish(CommandSample{RobotId(1), 0, 0.2, false});
  ASSERT_TRUE(delivered.waitFor(1));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (transport.drops().count(Topic::kCommand, DropReason::kWrongPublisher) < 1 &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(transport.drops().count(Topic::kCommand, DropReason::kWrongPublisher), 1);
  ASSERT_EQ(delivered.samples().size(), 1u);
  EXPECT_EQ(std::get<CommandSample>(delivered.samples()[0]).robot, RobotId(1));
}

TEST(FastDdsTransport, RejectsAnUnknownParticipantProfileNamingIt) {
  FastDdsOptions options = loopbackOptions();
  options.participant_profile = "nonsense";
  try {
    FastDdsTransport transport(options);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("nonsense"), std::string::npos);
  }
}

}  // namespace
}  // namespace igmpc::dds
