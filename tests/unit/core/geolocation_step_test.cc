// SPDX-License-Identifier: Apache-2.0
// The two halves of a geolocation step that the agents and the fusion centre split between
// them (eqs. 16-17): an agent's robotStepOutput and the centre's fuseStep. The runtime's
// equality with the in-process mission rests on these: fusion that does not depend on the order
// samples arrive in, and every contribution and detection counted exactly once.
#include "igmpc/mission/geolocation_step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "igmpc/core/error.h"

namespace igmpc {
namespace {

TargetBelief targetAt(int id, const Eigen::Vector3d& estimate) {
  TargetBelief target;
  target.id = TargetId(id);
  target.estimate = estimate;
  target.information = Eigen::Vector3d(0.02, 0.03, 0.01).asDiagonal();
  return target;
}

CameraObservation observationOf(const BearingElevationCamera& camera, int robot,
                                const UavPose& pose, int target, const Eigen::Vector3d& truth) {
  CameraObservation observation;
  observation.step = 4;
  observation.robot = RobotId(robot);
  observation.target = TargetId(target);
  observation.measurement = camera.observe(pose, truth) + Eigen::Vector2d(0.004, -0.006);
  return observation;
}

bool sameBelief(const GeolocationBelief& a, const GeolocationBelief& b) {
  if (a.targets().size() != b.targets().size()) return false;
  for (const TargetBelief& target : a.targets()) {
    const TargetBelief* other = b.find(target.id);
    if (other == nullptr || other->estimate != target.estimate ||
        other->information != target.information) {
      return false;
    }
  }
  return true;
}

// Three UAVs over two targets the belief holds (1, 2) and one it does not (9), each seen by two
// UAVs: the robots' outputs and views of one step.
struct Step {
  BearingElevationCamera camera{CameraParameters{}};
  std::vector<UavPose> poses = {UavPose{0.0, 0.0, 300.0, 0.3, 0.05},
                                UavPose{40.0, 60.0, 350.0, -2.0, -0.1},
                                UavPose{-20.0, 30.0, 400.0, 1.5, 0.0}};
  Eigen::Vector3d truth_1{10.0, 20.0, 0.0}, truth_2{-15.0, 35.0, 0.0}, truth_9{25.0, 5.0, 0.0};
  GeolocationBelief belief{
      std::vector<TargetBelief>{targetAt(1, truth_1 + Eigen::Vector3d(4.0, -3.0, 1.0)),
                                targetAt(2, truth_2 + Eigen::Vector3d(-2.0, 5.0, -1.0))}};
  std::vector<std::vector<CameraObservation>> observations;
  std::vector<InformationContribution> contributions;
  std::vector<CameraObservation> detections;
  std::map<RobotId, RobotView> views;
  TargetInitialisation initialisation;

  Step() {
    observations = {{observationOf(camera, 0, poses[0], 1, truth_1),
                     observationOf(camera, 0, poses[0], 9, truth_9)},
                    {observationOf(camera, 1, poses[1], 2, truth_2),
                     observationOf(camera, 1, poses[1], 1, truth_1)},
                    {observationOf(camera, 2, poses[2], 9, truth_9),
                     observationOf(camera, 2, poses[2], 2, truth_2)}};
    for (int robot = 0; robot < 3; ++robot) {
      const RobotStepOutput output =
          robotStepOutput(camera, poses[robot], belief, observations[robot]);
      contributions.insert(contributions.end(), output.contributions.begin(),
                           output.contributions.end());
      detections.insert(detections.end(), output.detections.begin(), output.detections.end());
      views[RobotId(robot)] = RobotView{&camera, poses[robot]};
    }
  }
};

TEST(RobotStepOutput, KnownTargetsGiveContributionsAtTheFusedEstimateAndNewOnesDetections) {
  const Step step;
  const RobotStepOutput output =
      robotStepOutput(step.camera, step.poses[0], step.belief, step.observations[0]);
  ASSERT_EQ(output.contributions.size(), 1u);
  ASSERT_EQ(output.detections.size(), 1u);
  const InformationContribution expected = InformationFilter::contribution(
      step.camera, RobotId(0), 4, step.poses[0], *step.belief.find(TargetId(1)),
      step.observations[0][0].measurement);
  EXPECT_EQ(output.contributions[0].target, TargetId(1));
  EXPECT_EQ(output.contributions[0].robot, RobotId(0));
  EXPECT_EQ(output.contributions[0].step, 4);
  EXPECT_EQ(output.contributions[0].information, expected.information);
  EXPECT_EQ(output.contributions[0].information_vector, expected.information_vector);
  EXPECT_EQ(output.detections[0].target, TargetId(9));
  EXPECT_EQ(output.detections[0].measurement, step.observations[0][1].measurement);
}

TEST(FuseStep, EveryArrivalOrderGivesTheSameBeliefBitForBit) {
  const Step step;
  ASSERT_EQ(step.contributions.size(), 4u);
  ASSERT_EQ(step.detections.size(), 2u);
  const GeolocationBelief reference =
      fuseStep(step.belief, step.contributions, step.detections, step.views, step.initialisation);
  ASSERT_TRUE(reference.contains(TargetId(9)));
  std::mt19937_64 random(3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<InformationContribution> contributions = step.contributions;
    std::vector<CameraObservation> detections = step.detections;
    std::shuffle(contributions.begin(), contributions.end(), random);
    std::shuffle(detections.begin(), detections.end(), random);
    EXPECT_TRUE(sameBelief(
        fuseStep(step.belief, contributions, detections, step.views, step.initialisation),
        reference))
        << "trial " << trial;
  }
}

TEST(FuseStep, EachContributionAndDetectionCountsExactlyOnce) {
  const Step step;
  const GeolocationBelief fused =
      fuseStep(step.belief, step.contributions, step.detections, step.views, step.initialisation);
  // The known targets: prior information plus each of their two contributions, once (eq. 16).
  for (int id : {1, 2}) {
    Eigen::Matrix3d information = step.belief.at(TargetId(id)).information;
    int count = 0;
    for (const InformationContribution& c : step.contributions) {
      if (c.target != TargetId(id)) continue;
      information += c.information;
      ++count;
    }
    EXPECT_EQ(count, 2);
    EXPECT_LE((fused.at(TargetId(id)).information - information).norm(),
              1e-12 * information.norm());
  }
  // The new target: initialised from the lowest robot's detection (robot 0), robot 2's
  // detection then fused as one contribution at that initial estimate.
  const TargetBelief initial =
      InformationFilter::initialise(step.camera, TargetId(9), step.poses[0],
                                    step.observations[0][1].measurement, step.initialisation);
  const InformationContribution second = InformationFilter::contribution(
      step.camera, RobotId(2), 4, step.poses[2], initial, step.observations[2][0].measurement);
  const Eigen::Matrix3d expected = initial.information + second.information;
  EXPECT_LE((fused.at(TargetId(9)).information - expected).norm(), 1e-12 * expected.norm());
  // Fusing a contribution twice is visible: the ledger, not fuseStep, keeps it to once.
  std::vector<InformationContribution> doubled = step.contributions;
  doubled.push_back(step.contributions.front());
  EXPECT_FALSE(sameBelief(
      fuseStep(step.belief, doubled, step.detections, step.views, step.initialisation), fused));
}

TEST(FuseStep, ADetectionFromARobotWithoutAViewIsRefused) {
  const Step step;
  std::map<RobotId, RobotView> views = step.views;
  views.erase(RobotId(0));
  EXPECT_THROW(
      fuseStep(step.belief, step.contributions, step.detections, views, step.initialisation),
      InvalidArgument);
}

}  // namespace
}  // namespace igmpc
