// SPDX-License-Identifier: Apache-2.0
#include "igmpc/refine/geolocation_refinement_nlp.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>

#include "igmpc/core/error.h"
#include "refinement_instances.h"

namespace igmpc {
namespace {

const Objective kInformationObjective(Measure::kMinEigenvalue, MatrixKind::kInformation);

/// A random instance's prediction and its EETS plan (all-zero rolls if the EETS found none).
struct PlannedInstance {
  testing::RefinementInstance instance;
  GeolocationPrediction problem;
  std::vector<std::vector<double>> seed;
};

PlannedInstance plannedInstance(std::uint64_t seed, int horizon) {
  testing::RefinementInstance instance = testing::randomRefinementInstance(seed, horizon);
  instance.config.settings.refine = false;
  const GeolocationPlanner planner(instance.config);
  GeolocationPrediction problem(instance.config.uavs, instance.poses, instance.belief,
                                planner.safeRegion(instance.belief), kInformationObjective,
                                instance.config.step_seconds, instance.config.arc_samples);
  std::mt19937_64 random(seed);
  GeolocationPlanningResult result = planner.plan(instance.poses, instance.belief,
                                                  kInformationObjective, random, Deadline::never());
  std::vector<std::vector<double>> controls = result.plan.controls;
  if (controls.empty()) controls.assign(horizon, std::vector<double>(2, 0.0));
  return {std::move(instance), std::move(problem), std::move(controls)};
}

/// The seed's rolls moved by up to `spread` [rad] inside the variable bounds, s scaled by
/// [0.5, 1.5].
Eigen::VectorXd perturbed(const GeolocationRefinementNlp& nlp, std::mt19937_64& random,
                          double spread) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd x = nlp.seedPoint();
  for (int v = 0; v < nlp.epigraphIndex(); ++v) {
    x(v) =
        std::clamp(x(v) + spread * uniform(random), nlp.variableLower()(v), nlp.variableUpper()(v));
  }
  x(nlp.epigraphIndex()) *= 1.0 + 0.5 * uniform(random);
  return x;
}

bool withinBounds(const GeolocationRefinementNlp& nlp, const Eigen::VectorXd& g) {
  for (int row = 0; row < nlp.constraintCount(); ++row) {
    if (g(row) < nlp.constraintLower()(row) || g(row) > nlp.constraintUpper()(row)) return false;
  }
  return true;
}

TEST(GeolocationRefinementNlp, JacobianEqualsCentralDifferences) {
  // Central differences with step 1e-6 have truncation error ~ 1e-12 |g'''| and rounding error
  // ~ 1e-10 |g|; with the scales used (rows of order 1, positions in metres) an absolute error
  // of 1e-5 (1 + |J|) bounds both while any slip in the chain rule shows up far above it.
  std::mt19937_64 random(7);
  int compared = 0;
  int roll_sensitive_minors = 0;
  for (double softness : {0.1, 0.03}) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const PlannedInstance planned = plannedInstance(100 + seed, 3 + static_cast<int>(seed % 3));
      RefinementNlpSettings settings;
      settings.field_of_view_softness = softness;
      const GeolocationRefinementNlp nlp(planned.problem, planned.seed, settings);
      const Eigen::VectorXd x = perturbed(nlp, random, 0.05);
      Eigen::VectorXd g;
      Eigen::MatrixXd jacobian;
      nlp.evaluate(x, &g, &jacobian);
      ASSERT_EQ(jacobian.rows(), nlp.constraintCount());
      ASSERT_EQ(jacobian.cols(), nlp.variableCount());
      constexpr double kStep = 1e-6;
      for (int v = 0; v < nlp.variableCount(); ++v) {
        Eigen::VectorXd forward = x, backward = x;
        forward(v) += kStep;
        backward(v) -= kStep;
        Eigen::VectorXd g_forward, g_backward;
        nlp.evaluate(forward, &g_forward);
        nlp.evaluate(backward, &g_backward);
        const Eigen::VectorXd numeric = (g_forward - g_backward) / (2.0 * kStep);
        for (int row = 0; row < nlp.constraintCount(); ++row) {
          EXPECT_NEAR(jacobian(row, v), numeric(row), 1e-5 * (1.0 + std::abs(numeric(row))))
              << "row " << row << " variable " << v << " seed " << seed;
          ++compared;
        }
      }
      // The minors must feel the rolls (through the smooth field-of-view weight and H).
      for (int j = 0; j < planned.problem.targetCount(); ++j) {
        for (int order = 0; order < 3; ++order) {
          const int row = nlp.minorRow(j, order);
          if (jacobian.row(row).head(nlp.epigraphIndex()).cwiseAbs().maxCoeff() > 1e-6) {
            ++roll_sensitive_minors;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(roll_sensitive_minors, 10);
}

TEST(GeolocationRefinementNlp, SeedPointSatisfiesTheEigenvalueConstraints) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const PlannedInstance planned = plannedInstance(200 + seed, 4);
    const GeolocationRefinementNlp nlp(planned.problem, planned.seed);
    const Eigen::VectorXd x = nlp.seedPoint();
    double smallest = std::numeric_limits<double>::infinity();
    for (const Eigen::Matrix3d& information : nlp.smoothInformation(x)) {
      smallest = std::min(
          smallest, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(information).eigenvalues()(0));
    }
    const double s = nlp.epigraphScale() * x(nlp.epigraphIndex());
    EXPECT_LT(s, smallest);
    EXPECT_GT(s, 0.99 * smallest);
    Eigen::VectorXd g;
    nlp.evaluate(x, &g);
    // s below every block's smallest eigenvalue makes every block of I - s I positive definite,
    // so all its leading minors are positive.
    for (int j = 0; j < planned.problem.targetCount(); ++j) {
      for (int order = 0; order < 3; ++order) {
        EXPECT_GT(g(nlp.minorRow(j, order)), 0.0) << "target " << j << " order " << order;
      }
    }
  }
}

TEST(GeolocationRefinementNlp, SharpWeightReproducesTheExactPredictedInformation) {
  // As the softness shrinks the smooth weight becomes the hard visibility test of eq. 26, so the
  // NLP's I_j(N) must equal the exact rollout's for a plan with no target near a cone's edge.
  int compared = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const PlannedInstance planned = plannedInstance(300 + seed, 4);
    const auto node = planned.problem.rollout(planned.seed);
    if (!node) continue;
    RefinementNlpSettings settings;
    settings.field_of_view_softness = 1e-5;
    const GeolocationRefinementNlp nlp(planned.problem, planned.seed, settings);
    const std::vector<Eigen::Matrix3d> smooth = nlp.smoothInformation(nlp.seedPoint());
    ASSERT_EQ(smooth.size(), node->information.size());
    for (std::size_t j = 0; j < smooth.size(); ++j) {
      EXPECT_LT((smooth[j] - node->information[j]).norm(), 1e-6 * node->information[j].norm())
          << "seed " << seed << " target " << j;
      ++compared;
    }
  }
  EXPECT_GT(compared, 15);
}

TEST(GeolocationRefinementNlp, PointsWithinAllBoundsPassTheExactRollout) {
  // The clearances (chord allowance, margins, tightened rate) make every NLP-feasible roll
  // sequence feasible for the exact rollout: bank, rate, area and every zone on every sub-arc.
  std::mt19937_64 random(11);
  int feasible = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const PlannedInstance planned = plannedInstance(400 + seed, 3 + static_cast<int>(seed % 3));
    const GeolocationRefinementNlp nlp(planned.problem, planned.seed);
    for (int trial = 0; trial < 40; ++trial) {
      const Eigen::VectorXd x = perturbed(nlp, random, 0.3);
      Eigen::VectorXd g;
      nlp.evaluate(x, &g);
      if (!withinBounds(nlp, g)) continue;
      // Rows constrain the rolls exactly as given; no projection may be needed.
      const std::vector<std::vector<double>> controls = nlp.controls(x);
      for (int t = 0; t < nlp.horizonSteps(); ++t) {
        for (int i = 0; i < nlp.robotCount(); ++i) {
          EXPECT_DOUBLE_EQ(controls[t][i], x(nlp.rollIndex(t, i)));
        }
      }
      EXPECT_TRUE(planned.problem.rollout(controls).has_value()) << "seed " << seed;
      ++feasible;
    }
  }
  EXPECT_GT(feasible, 50);
}

TEST(GeolocationRefinementNlp, ControlsAreProjectedOntoBankAndRateLimits) {
  const PlannedInstance planned = plannedInstance(500, 5);
  const GeolocationRefinementNlp nlp(planned.problem, planned.seed);
  Eigen::VectorXd x = nlp.seedPoint();
  for (int t = 0; t < nlp.horizonSteps(); ++t) {
    for (int i = 0; i < nlp.robotCount(); ++i) x(nlp.rollIndex(t, i)) = (t % 2 == 0 ? 2.0 : -2.0);
  }
  const std::vector<std::vector<double>> controls = nlp.controls(x);
  for (int i = 0; i < nlp.robotCount(); ++i) {
    const UavParameters& limits = planned.problem.uavs()[i].model.parameters();
    double previous = planned.problem.root().poses[i].roll;
    for (int t = 0; t < nlp.horizonSteps(); ++t) {
      EXPECT_LE(std::abs(controls[t][i]), limits.bank_limit + 1e-15);
      EXPECT_LE(std::abs(controls[t][i] - previous), limits.roll_rate_limit + 1e-15);
      previous = controls[t][i];
    }
  }
}

/// The rows of g(x) outside their bounds, ignoring the eigenvalue (minor) rows.
int violatedPositionRows(const GeolocationRefinementNlp& nlp, int targets,
                         const Eigen::VectorXd& x) {
  Eigen::VectorXd g;
  nlp.evaluate(x, &g);
  int violated = 0;
  for (int row = 0; row < nlp.constraintCount(); ++row) {
    if (row >= nlp.minorRow(0, 0) && row <= nlp.minorRow(targets - 1, 2)) continue;
    if (g(row) < nlp.constraintLower()(row) || g(row) > nlp.constraintUpper()(row)) ++violated;
  }
  return violated;
}

TEST(GeolocationRefinementNlp, ZoneThatGrewOverTheUavOnlyDemandsThatItLeaves) {
  // A 30 m zone centred 10 m north of the UAV contains it. Flying south (away) leaves it: the
  // rollout accepts that and so must the NLP, which a clearance row would not (the UAV starts
  // inside). Flying north (towards the centre) is rejected by both.
  const testing::RefinementInstance instance = testing::randomRefinementInstance(600, 3);
  const std::vector<PlanningUav> uavs{instance.config.uavs[0]};
  const GeolocationBelief belief({instance.belief.targets()[0]});
  const SafeRegion region(WorkingArea(), {{TargetId(0), Eigen::Vector2d(0.0, 10.0), 30.0}});
  const std::vector<std::vector<double>> straight(3, std::vector<double>{0.0});
  for (const double heading : {-kPi / 2.0, kPi / 2.0}) {
    UavPose pose;
    pose.altitude = 80.0;
    pose.heading = heading;
    const GeolocationPrediction problem(uavs, {pose}, belief, region, kInformationObjective, 1.0,
                                        4);
    const GeolocationRefinementNlp nlp(problem, straight);
    const int violated = violatedPositionRows(nlp, 1, nlp.seedPoint());
    if (heading < 0.0) {
      EXPECT_TRUE(problem.rollout(straight).has_value());
      EXPECT_EQ(violated, 0);
    } else {
      EXPECT_FALSE(problem.rollout(straight).has_value());
      EXPECT_GT(violated, 0);
    }
  }
}

TEST(GeolocationRefinementNlp, SetUpAndEvaluationStopAtAPassedDeadline) {
  const PlannedInstance planned = plannedInstance(710, 5);
  Deadline passed;
  passed.at = Clock::now() - std::chrono::seconds(1);
  EXPECT_FALSE(GeolocationRefinementNlp::create(planned.problem, planned.seed, {}, passed));
  const std::optional<GeolocationRefinementNlp> built =
      GeolocationRefinementNlp::create(planned.problem, planned.seed, {}, Deadline::never());
  ASSERT_TRUE(built.has_value());
  // The deadline-free constructor builds the same NLP.
  const GeolocationRefinementNlp nlp(planned.problem, planned.seed);
  EXPECT_EQ(built->seedPoint(), nlp.seedPoint());
  EXPECT_EQ(built->constraintLower(), nlp.constraintLower());
  EXPECT_EQ(built->jacobianStructure(), nlp.jacobianStructure());
  Eigen::VectorXd g, g_in_time;
  Eigen::MatrixXd jacobian, jacobian_in_time;
  EXPECT_FALSE(nlp.evaluate(nlp.seedPoint(), &g, &jacobian, passed));
  nlp.evaluate(nlp.seedPoint(), &g, &jacobian);
  ASSERT_TRUE(nlp.evaluate(nlp.seedPoint(), &g_in_time, &jacobian_in_time, Deadline::never()));
  EXPECT_EQ(g_in_time, g);
  EXPECT_EQ(jacobian_in_time, jacobian);
  // Bad input is refused before the deadline is looked at.
  EXPECT_THROW(GeolocationRefinementNlp::create(planned.problem, {}, {}, passed), InvalidArgument);
}

TEST(GeolocationRefinementNlp, RejectsRaggedSeedsAndNamesBadSettings) {
  const PlannedInstance planned = plannedInstance(700, 3);
  EXPECT_THROW(GeolocationRefinementNlp(planned.problem, {}), InvalidArgument);
  EXPECT_THROW(GeolocationRefinementNlp(planned.problem, {{0.0}}), InvalidArgument);
  RefinementNlpSettings settings;
  settings.field_of_view_softness = 0.0;
  EXPECT_NE(settings.validate().find("field_of_view_softness"), std::string::npos);
  settings = {};
  settings.zone_margin = -1.0;
  EXPECT_NE(settings.validate().find("zone_margin"), std::string::npos);
  settings = {};
  settings.escape_margin = 0.5;
  EXPECT_NE(settings.validate().find("escape_margin"), std::string::npos);
  EXPECT_TRUE(RefinementNlpSettings().validate().empty());
  try {
    settings = {};
    settings.area_margin = std::nan("");
    GeolocationRefinementNlp nlp(planned.problem, planned.seed, settings);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("area_margin"), std::string::npos);
  }
}

}  // namespace
}  // namespace igmpc
