// SPDX-License-Identifier: Apache-2.0
// One typed suite that checks every analytic Jacobian of the core against central finite
// differences. Each type is an adapter: a sampler of random evaluation points (a `Context`), the
// function of the input being differentiated, and the analytic Jacobian the core returns.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/sensors/bearing_elevation_camera.h"
#include "igmpc/sensors/range_bearing_sensor.h"
#include "random_matrices.h"

namespace igmpc {
namespace {

double uniform(std::mt19937_64& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

/// A roll command that also exercises roll = 0 and the small-angle series of the arc integration.
double sampleRoll(std::mt19937_64& random, double bank_limit) {
  const double choice = uniform(random, 0.0, 1.0);
  if (choice < 0.1) return 0.0;
  if (choice < 0.2) return uniform(random, -1e-7, 1e-7);
  return uniform(random, -bank_limit, bank_limit);
}

/// A unit vector within `half_angle` of `axis` (uniform over the cap's disc projection), given
/// the orthonormal frame (axis, side, up) as rows of `frame`.
Eigen::Vector3d sampleInCone(std::mt19937_64& random, const Eigen::Matrix3d& frame,
                             double half_angle) {
  const double off_axis = half_angle * std::sqrt(uniform(random, 0.0, 1.0));
  const double around = uniform(random, -kPi, kPi);
  const Eigen::Vector3d in_frame(std::cos(off_axis), std::sin(off_axis) * std::cos(around),
                                 std::sin(off_axis) * std::sin(around));
  return frame.transpose() * in_frame;
}

UavPose sampleUavPose(std::mt19937_64& random, double bank_limit) {
  UavPose pose;
  pose.x = uniform(random, -2000.0, 2000.0);
  pose.y = uniform(random, -2000.0, 2000.0);
  pose.altitude = uniform(random, 50.0, 1000.0);
  pose.heading = uniform(random, -kPi, kPi);
  pose.roll = uniform(random, -bank_limit, bank_limit);
  return pose;
}

// ---------------------------------------------------------------------------------------------
// Adapters. Each provides: kName, Context, sample(random), input(context),
// function(context, input), jacobian(context), and angularOutputs() (output rows that are angles,
// whose differences are wrapped to (-pi, pi]).

/// UavModel::propagate: d(x, y, heading)_next / d(x, y, heading).
struct UavPropagatePose {
  static constexpr const char* kName = "UavPropagatePose";
  struct Context {
    UavParameters parameters;
    UavPose pose;
    double roll_command = 0.0;
    double dt = 1.0;
  };
  static Context sample(std::mt19937_64& random) {
    Context context;
    context.parameters.speed = uniform(random, 15.0, 40.0);
    context.pose = sampleUavPose(random, context.parameters.bank_limit);
    context.roll_command = sampleRoll(random, context.parameters.bank_limit);
    context.dt = uniform(random, 0.1, 5.0);
    return context;
  }
  static Eigen::VectorXd input(const Context& context) {
    return Eigen::Vector3d(context.pose.x, context.pose.y, context.pose.heading);
  }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    UavPose pose = context.pose;
    pose.x = input(0);
    pose.y = input(1);
    pose.heading = input(2);
    const UavPose next =
        UavModel(context.parameters).propagate(pose, context.roll_command, context.dt);
    return Eigen::Vector3d(next.x, next.y, next.heading);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix3d J_pose;
    UavModel(context.parameters).propagate(context.pose, context.roll_command, context.dt, &J_pose);
    return J_pose;
  }
  static std::vector<int> angularOutputs() { return {2}; }
};

/// UavModel::rollJacobian: d(x, y, heading)_next / d roll_command.
struct UavRollCommand {
  static constexpr const char* kName = "UavRollCommand";
  using Context = UavPropagatePose::Context;
  static Context sample(std::mt19937_64& random) { return UavPropagatePose::sample(random); }
  static Eigen::VectorXd input(const Context& context) {
    return Eigen::Matrix<double, 1, 1>(context.roll_command);
  }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    const UavPose next = UavModel(context.parameters).propagate(context.pose, input(0), context.dt);
    return Eigen::Vector3d(next.x, next.y, next.heading);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    return UavModel(context.parameters)
        .rollJacobian(context.pose, context.roll_command, context.dt);
  }
  static std::vector<int> angularOutputs() { return {2}; }
};

/// Shared evaluation point of the unicycle adapters.
struct UnicycleContext {
  PlanarPose pose;
  UnicycleControl control;
  double dt = 0.4;
  Eigen::Vector2d noise;

  static UnicycleContext sample(std::mt19937_64& random) {
    UnicycleContext context;
    context.pose = PlanarPose(uniform(random, -20.0, 20.0), uniform(random, -20.0, 20.0),
                              uniform(random, -kPi, kPi));
    context.control.velocity = uniform(random, -1.0, 1.0);
    context.control.turn_rate = uniform(random, -1.0, 1.0);
    context.dt = uniform(random, 0.05, 1.0);
    context.noise = Eigen::Vector2d(uniform(random, -0.2, 0.2), uniform(random, -0.2, 0.2));
    return context;
  }
  static UnicycleModel model() { return UnicycleModel(Eigen::Matrix2d::Identity() * 0.01); }
};

/// UnicycleModel::propagate: F1 = d pose_next / d pose (eq. 11).
struct UnicycleF1 {
  static constexpr const char* kName = "UnicycleF1";
  using Context = UnicycleContext;
  static Context sample(std::mt19937_64& random) { return UnicycleContext::sample(random); }
  static Eigen::VectorXd input(const Context& context) { return context.pose; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return UnicycleContext::model().propagate(input, context.control, context.dt, context.noise);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix3d F1;
    UnicycleContext::model().propagate(context.pose, context.control, context.dt, context.noise,
                                       &F1);
    return F1;
  }
  static std::vector<int> angularOutputs() { return {2}; }
};

/// UnicycleModel::propagate: F2 = d pose_next / d (dv, dw) (eq. 11).
struct UnicycleF2 {
  static constexpr const char* kName = "UnicycleF2";
  using Context = UnicycleContext;
  static Context sample(std::mt19937_64& random) { return UnicycleContext::sample(random); }
  static Eigen::VectorXd input(const Context& context) { return context.noise; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return UnicycleContext::model().propagate(context.pose, context.control, context.dt, input);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix<double, 3, 2> F2;
    UnicycleContext::model().propagate(context.pose, context.control, context.dt, context.noise,
                                       nullptr, &F2);
    return F2;
  }
  static std::vector<int> angularOutputs() { return {2}; }
};

/// BearingElevationCamera::observe: H = dh/d target (eqs. 5, 17) for targets inside the field of
/// view, seen from random poses and rolls.
struct CameraObserve {
  static constexpr const char* kName = "CameraObserve";
  struct Context {
    CameraParameters parameters;
    UavPose pose;
    Eigen::Vector3d target;
  };
  static Context sample(std::mt19937_64& random) {
    Context context;
    context.pose = sampleUavPose(random, 0.5236);
    const Eigen::Matrix3d axes = cameraAxes(context.pose.heading, context.pose.roll);
    const Eigen::Vector3d direction =
        sampleInCone(random, axes, 0.999 * context.parameters.half_field_of_view);
    context.target = context.pose.position() + uniform(random, 50.0, 3000.0) * direction;
    return context;
  }
  static Eigen::VectorXd input(const Context& context) { return context.target; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return BearingElevationCamera(context.parameters).observe(context.pose, input);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix<double, 2, 3> H;
    BearingElevationCamera(context.parameters).observe(context.pose, context.target, &H);
    return H;
  }
  static std::vector<int> angularOutputs() { return {0, 1}; }
};

/// bearingElevation<double> directly: d(bearing, elevation)/d line_of_sight, for arbitrary sensor
/// axes (random rotations as well as camera axes) and lines of sight up to 80 degrees off axis.
struct BearingElevationFunction {
  static constexpr const char* kName = "BearingElevationFunction";
  struct Context {
    Eigen::Matrix3d axes;
    Eigen::Vector3d line_of_sight;
  };
  static Context sample(std::mt19937_64& random) {
    Context context;
    if (uniform(random, 0.0, 1.0) < 0.5) {
      context.axes = testing::randomRotation(random);
    } else {
      context.axes = cameraAxes(uniform(random, -kPi, kPi), uniform(random, -1.2, 1.2));
    }
    context.line_of_sight =
        uniform(random, 1.0, 1000.0) * sampleInCone(random, context.axes, degreesToRadians(80.0));
    return context;
  }
  static Eigen::VectorXd input(const Context& context) { return context.line_of_sight; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return bearingElevation<double>(context.axes, input);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix<double, 2, 3> H;
    bearingElevation<double>(context.axes, context.line_of_sight, &H);
    return H;
  }
  static std::vector<int> angularOutputs() { return {0, 1}; }
};

/// Shared evaluation point of the range-bearing adapters.
struct RangeBearingContext {
  PlanarPose pose;
  Eigen::Vector2d feature;
  Eigen::Vector2d measurement;  // (range, bearing) for the inverse observation

  static RangeBearingContext sample(std::mt19937_64& random) {
    RangeBearingContext context;
    context.pose = PlanarPose(uniform(random, -10.0, 10.0), uniform(random, -10.0, 10.0),
                              uniform(random, -kPi, kPi));
    const double range = uniform(random, 0.5, 10.0);
    const double angle = uniform(random, -kPi, kPi);
    context.feature =
        context.pose.head<2>() + range * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    context.measurement = Eigen::Vector2d(uniform(random, 0.5, 10.0), uniform(random, -kPi, kPi));
    return context;
  }
  static RangeBearingSensor sensor() { return RangeBearingSensor(RangeBearingParameters{}); }
};

/// RangeBearingSensor::observe: dh/dx_r.
struct RangeBearingPose {
  static constexpr const char* kName = "RangeBearingPose";
  using Context = RangeBearingContext;
  static Context sample(std::mt19937_64& random) { return RangeBearingContext::sample(random); }
  static Eigen::VectorXd input(const Context& context) { return context.pose; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return RangeBearingContext::sensor().observe(input, context.feature);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix<double, 2, 3> J_pose;
    RangeBearingContext::sensor().observe(context.pose, context.feature, &J_pose);
    return J_pose;
  }
  static std::vector<int> angularOutputs() { return {1}; }
};

/// RangeBearingSensor::observe: dh/dx_f.
struct RangeBearingFeature {
  static constexpr const char* kName = "RangeBearingFeature";
  using Context = RangeBearingContext;
  static Context sample(std::mt19937_64& random) { return RangeBearingContext::sample(random); }
  static Eigen::VectorXd input(const Context& context) { return context.feature; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return RangeBearingContext::sensor().observe(context.pose, input);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix2d J_feature;
    RangeBearingContext::sensor().observe(context.pose, context.feature, nullptr, &J_feature);
    return J_feature;
  }
  static std::vector<int> angularOutputs() { return {1}; }
};

/// RangeBearingSensor::inverse: dg/dx_r.
struct InverseObservationPose {
  static constexpr const char* kName = "InverseObservationPose";
  using Context = RangeBearingContext;
  static Context sample(std::mt19937_64& random) { return RangeBearingContext::sample(random); }
  static Eigen::VectorXd input(const Context& context) { return context.pose; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return RangeBearingContext::sensor().inverse(input, context.measurement);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix<double, 2, 3> J_pose;
    RangeBearingContext::sensor().inverse(context.pose, context.measurement, &J_pose);
    return J_pose;
  }
  static std::vector<int> angularOutputs() { return {}; }
};

/// RangeBearingSensor::inverse: dg/dz.
struct InverseObservationMeasurement {
  static constexpr const char* kName = "InverseObservationMeasurement";
  using Context = RangeBearingContext;
  static Context sample(std::mt19937_64& random) { return RangeBearingContext::sample(random); }
  static Eigen::VectorXd input(const Context& context) { return context.measurement; }
  static Eigen::VectorXd function(const Context& context, const Eigen::VectorXd& input) {
    return RangeBearingContext::sensor().inverse(context.pose, input);
  }
  static Eigen::MatrixXd jacobian(const Context& context) {
    Eigen::Matrix2d J_measurement;
    RangeBearingContext::sensor().inverse(context.pose, context.measurement, nullptr,
                                          &J_measurement);
    return J_measurement;
  }
  static std::vector<int> angularOutputs() { return {}; }
};

// ---------------------------------------------------------------------------------------------

/// Fourth-order central differences, f' = (8 (f(x+h) - f(x-h)) - (f(x+2h) - f(x-2h))) / 12h, with
/// h = 1e-4 max(1, |input_i|) and angle outputs wrapped. The fourth-order stencil keeps both the
/// truncation error (h^4) and the round-off of outputs in the thousands of metres (eps |f| / h)
/// far below the 1e-6 tolerance.
template <typename Adapter>
Eigen::MatrixXd centralDifferences(const typename Adapter::Context& context) {
  const Eigen::VectorXd input = Adapter::input(context);
  const Eigen::VectorXd value = Adapter::function(context, input);
  const auto symmetricDifference = [&](int column, double offset) {
    Eigen::VectorXd plus = input;
    Eigen::VectorXd minus = input;
    plus(column) += offset;
    minus(column) -= offset;
    Eigen::VectorXd difference =
        Adapter::function(context, plus) - Adapter::function(context, minus);
    for (int row : Adapter::angularOutputs()) difference(row) = wrapAngle(difference(row));
    return difference;
  };
  Eigen::MatrixXd numeric(value.size(), input.size());
  for (int column = 0; column < input.size(); ++column) {
    const double step = 1e-4 * std::max(1.0, std::abs(input(column)));
    numeric.col(column) =
        (8.0 * symmetricDifference(column, step) - symmetricDifference(column, 2.0 * step)) /
        (12.0 * step);
  }
  return numeric;
}

template <typename Adapter>
class AnalyticJacobian : public ::testing::Test {};

using Adapters =
    ::testing::Types<UavPropagatePose, UavRollCommand, UnicycleF1, UnicycleF2, CameraObserve,
                     BearingElevationFunction, RangeBearingPose, RangeBearingFeature,
                     InverseObservationPose, InverseObservationMeasurement>;

struct AdapterNames {
  template <typename Adapter>
  static std::string GetName(int) {
    return Adapter::kName;
  }
};

TYPED_TEST_SUITE(AnalyticJacobian, Adapters, AdapterNames);

TYPED_TEST(AnalyticJacobian, MatchesCentralDifferencesAtRandomPoints) {
  constexpr int kSamples = 500;
  constexpr double kRelativeTolerance = 1e-6;
  std::mt19937_64 random(20240611);
  for (int sample = 0; sample < kSamples; ++sample) {
    const auto context = TypeParam::sample(random);
    const Eigen::MatrixXd analytic = TypeParam::jacobian(context);
    const Eigen::MatrixXd numeric = centralDifferences<TypeParam>(context);
    ASSERT_EQ(analytic.rows(), numeric.rows());
    ASSERT_EQ(analytic.cols(), numeric.cols());
    ASSERT_TRUE(analytic.allFinite()) << "sample " << sample;
    // Each column is compared relative to its own size, floored at a thousandth of the whole
    // Jacobian's, so that a wrong small column cannot hide behind a large one.
    for (int column = 0; column < analytic.cols(); ++column) {
      const double scale = std::max(analytic.col(column).norm(), 1e-3 * analytic.norm());
      ASSERT_LE((analytic.col(column) - numeric.col(column)).norm(), kRelativeTolerance * scale)
          << "sample " << sample << ", column " << column << "\nanalytic:\n"
          << analytic << "\nnumeric:\n"
          << numeric;
    }
  }
}

/// The samplers must produce what the suite claims to cover: camera targets inside the field of
/// view and bearing/elevation lines of sight in front of the sensor.
TEST(AnalyticJacobianSamplers, CameraTargetsLieInsideTheFieldOfView) {
  std::mt19937_64 random(7);
  for (int sample = 0; sample < 500; ++sample) {
    const CameraObserve::Context context = CameraObserve::sample(random);
    EXPECT_TRUE(BearingElevationCamera(context.parameters).visible(context.pose, context.target));
  }
}

TEST(AnalyticJacobianSamplers, BearingElevationLinesOfSightAreInFrontOfTheSensor) {
  std::mt19937_64 random(8);
  for (int sample = 0; sample < 500; ++sample) {
    const BearingElevationFunction::Context context = BearingElevationFunction::sample(random);
    const Eigen::Vector3d in_sensor = context.axes * context.line_of_sight;
    EXPECT_GT(in_sensor(0), 0.0);
  }
}

}  // namespace
}  // namespace igmpc
