// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace igmpc {

/// Pose of a fixed-wing UAV in the world frame (ENU: x east, y north, z up) [m, rad].
/// heading is measured counter-clockwise from +x; roll is positive with the left wing down,
/// which turns the aircraft left (heading increases). Altitude is held constant per UAV.
struct UavPose {
  double x = 0.0;         ///< East [m].
  double y = 0.0;         ///< North [m].
  double altitude = 0.0;  ///< z, held constant [m].
  double heading = 0.0;   ///< Counter-clockwise from +x [rad].
  double roll = 0.0;      ///< The roll being held (the last control applied) [rad].

  /// (x, y, altitude) [m].
  Eigen::Vector3d position() const { return {x, y, altitude}; }
};

/// Limits and constants of one UAV (Section 4.2).
struct UavParameters {
  double speed = 30.0;         ///< Constant airspeed V [m/s].
  double bank_limit = 0.5236;  ///< |roll| <= bank_limit [rad].
  /// Largest change of roll between consecutive steps [rad per step]; infinity means none.
  double roll_rate_limit = std::numeric_limits<double>::infinity();
};

/// Exact integration over `dt` of the coordinated turn psi_dot = g tan(roll) / V at constant
/// speed and roll (the control is constant on [k, k+1), eq. 1). Templated so automatic
/// differentiation can pass through it. Writes the new planar position and heading.
template <typename T>
void integrateCoordinatedTurn(const T& x, const T& y, const T& heading, const T& roll, double speed,
                              double dt, T* x_next, T* y_next, T* heading_next) {
  using std::abs;
  using std::cos;
  using std::sin;
  using std::tan;
  constexpr double kGravity = 9.80665;
  const T turn_rate = kGravity * tan(roll) / speed;
  const T swept = turn_rate * dt;
  *heading_next = heading + swept;
  // sin(h + s) - sin(h) = 2 cos(h + s/2) sin(s/2): the chord form is well conditioned as s -> 0.
  const T half = swept / 2.0;
  T chord_over_swept;  // sin(s/2) / (s/2)
  if (abs(half) < T(1e-6)) {
    chord_over_swept = T(1.0) - half * half / 6.0;
  } else {
    chord_over_swept = sin(half) / half;
  }
  const T distance = speed * dt * chord_over_swept;
  *x_next = x + distance * cos(heading + half);
  *y_next = y + distance * sin(heading + half);
}

/// Kinematics of a UAV flying a coordinated turn at constant speed and altitude.
class UavModel {
 public:
  /// Throws InvalidArgument unless speed > 0, bank_limit in (0, pi/2) and roll_rate_limit > 0.
  explicit UavModel(const UavParameters& parameters);

  /// The limits and constants it was built with.
  const UavParameters& parameters() const { return parameters_; }

  /// Propagates `pose` over `dt` [s] holding `roll_command` [rad]; the new pose carries that roll.
  /// If `J_pose` is given it receives d(x, y, heading)_next / d(x, y, heading).
  UavPose propagate(const UavPose& pose, double roll_command, double dt,
                    Eigen::Matrix3d* J_pose = nullptr) const;

  /// Derivative of the new (x, y, heading) with respect to the roll command.
  Eigen::Vector3d rollJacobian(const UavPose& pose, double roll_command, double dt) const;

  /// True if the command respects the bank limit and, from the pose's current roll, the
  /// roll-rate limit (the admissible set U_i(k) of eq. 2).
  bool admissible(const UavPose& pose, double roll_command) const;
  /// The roll command nearest `target` that the roll-rate limit allows from roll `current`:
  /// `target` itself if it is within one step (admissible's tolerance), else one step towards it.
  double rollTowards(double current, double target) const;

  /// Turn rate [rad/s] for a roll [rad].
  double turnRate(double roll) const;

 private:
  UavParameters parameters_;
};

}  // namespace igmpc
