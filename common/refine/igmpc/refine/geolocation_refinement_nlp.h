// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"

namespace igmpc {

/// How the refinement NLP smooths the hard parts of the N-step prediction (eq. 26) and how far it
/// keeps from the hard constraints, so that a converged point also passes the exact rollout.
struct RefinementNlpSettings {
  /// Width delta [rad] of the smooth field-of-view weight that replaces the hard visibility test
  /// j in J_i(k) of eq. 26:
  ///   w = 1 / (1 + exp(-(cos(angle) - cos(half_fov)) / (sin(half_fov) * delta))),
  /// where `angle` is the angle between the line of sight and the boresight. Near the cone's edge
  /// the exponent is (half_fov - angle) / delta, so w goes from 12% to 88% over 4 delta of angle.
  /// Smaller is closer to the hard test but gives the solver less slope to pull a target in
  /// from outside the cone; docs/refinement.md measured 0.1 as the best single value for the
  /// paper's +-15 degree camera (the refiner then sharpens it, see IpoptRefinerOptions).
  double field_of_view_softness = 0.1;
  /// Margin [rad] inside each camera's half field of view where the smooth weight is centred
  /// (half_fov is replaced by half_fov - margin above), so that predicted observations keep off
  /// the cone's edge, where an error in the target estimate loses them. The refiner also ranks
  /// candidate plans by their objective under the narrowed cone (IpoptGeolocationRefiner).
  double field_of_view_margin = 0.0;
  /// Extra clearance [m] kept from every no-go zone, on top of the chord allowance that makes the
  /// straight segments between arc samples clear (see GeolocationRefinementNlp).
  double zone_margin = 0.5;
  /// Clearance [m] kept inside every finite side of the working area.
  double area_margin = 0.5;
  /// Amount [rad] the roll-rate limit is tightened by, so solver tolerance cannot break it.
  double rate_margin = 1e-6;
  /// Least growth of the squared distance from a zone's centre per arc sample, in units of
  /// rho_z^2, while escaping a zone that has grown over the UAV (strict growth in the rollout).
  double escape_margin = 1e-3;

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

/// The continuous N-step problem of Section 3.3.2 as a smooth nonlinear programme, independent
/// of any solver. Variables (in this order):
///   x[t * n + i] = roll phi_i(t) of UAV i at step t [rad], t = 0..N-1 (N = seed steps),
///   x[n * N]     = s / epigraphScale(), the scaled epigraph variable.
/// Maximise s subject to (rows of g(x) in this order):
///   1. roll rate, t >= 1 and a finite limit:  |phi_i(t) - phi_i(t-1)| <= rate_i - rate_margin
///      (t = 0 folds |phi_i(0) - roll_i(root)| <= rate_i into the variable bounds with the bank
///      limit |phi_i(t)| <= bank_i);
///   2. per target j, the three leading principal minors of (I_j(N) - s I3) / c_j >= 0, the
///      smooth form of I_j(N) - s I3 >= 0 (PSD), with c_j = trace(I_j(N))/3 at the seed and
///      I_j(N) = I_j(0) + sum_{t, i} w H^T R_i^-1 H (eq. 26 with the smooth weight w);
///   3. for each step t, UAV i and arc sample a = 1..arc_samples (the sub-points the exact
///      rollout checks), the working area's finite sides as bounds on x and y (shrunk by
///      area_margin), then per no-go zone z: |p - c_z|^2 / rho_z^2 - 1 >= 0 with
///      rho_z^2 = (r_z + zone_margin)^2 + (L / 2)^2, where L = V dt / arc_samples bounds the
///      chord between two samples: two samples outside rho_z joined by a chord of length <= L
///      keep the whole chord outside r_z. A sample flown tau seconds after the root lies within
///      V tau of the root's position, so rows no roll sequence can make active are left out.
///      A zone that has grown over the UAV (root within rho_z) only demands that it leaves
///      (SafeRegion::containsPath): until the seed's path is outside rho_z, each sample's row is
///      (|p_q - c_z|^2 - |p_{q-1} - c_z|^2) / rho_z^2 >= escape_margin instead.
/// All positions and information matrices come from integrateCoordinatedTurn and
/// bearingElevation (the same templates the rollout uses); the Jacobian is exact, from Eigen's
/// forward-mode AutoDiff through them, chained step by step.
class GeolocationRefinementNlp {
 public:
  /// `seed_controls[t][i]` is the EETS plan (held steps expanded); it fixes the horizon and the
  /// scales c_j and epigraphScale(). Throws InvalidArgument on empty or ragged controls, a
  /// problem without targets, or invalid settings. Keeps a reference to `problem`, which must
  /// outlive it.
  GeolocationRefinementNlp(const GeolocationPrediction& problem,
                           const std::vector<std::vector<double>>& seed_controls,
                           const RefinementNlpSettings& settings = {});

  /// The same, built by `deadline`: nothing if it passes before the set-up is done (a seed of
  /// N steps for n UAVs near many zones has O(N^2 n zones) Jacobian entries to lay out, and the
  /// scales need one pass over the horizon). Throws as the constructor on bad input.
  static std::optional<GeolocationRefinementNlp> create(
      const GeolocationPrediction& problem, const std::vector<std::vector<double>>& seed_controls,
      const RefinementNlpSettings& settings, const Deadline& deadline);

  int robotCount() const { return robots_; }
  int horizonSteps() const { return steps_; }
  int variableCount() const { return robots_ * steps_ + 1; }
  int constraintCount() const { return constraints_; }
  int rollIndex(int step, int robot) const { return step * robots_ + robot; }
  /// Row of the leading principal minor of order `order` + 1 (0, 1, 2) of target `target`.
  int minorRow(int target, int order) const { return minor_rows_ + 3 * target + order; }
  int epigraphIndex() const { return robots_ * steps_; }
  /// s = epigraphScale() * x[epigraphIndex()]: the seed's smoothed minimum eigenvalue.
  double epigraphScale() const { return epigraph_scale_; }

  const Eigen::VectorXd& variableLower() const { return variable_lower_; }
  const Eigen::VectorXd& variableUpper() const { return variable_upper_; }
  /// Bounds of g(x); +-infinity where a side is free.
  const Eigen::VectorXd& constraintLower() const { return constraint_lower_; }
  const Eigen::VectorXd& constraintUpper() const { return constraint_upper_; }
  /// (row, column) of every structurally non-zero Jacobian entry, row-major.
  const std::vector<std::pair<int, int>>& jacobianStructure() const { return structure_; }

  /// The seed's rolls and s slightly below the seed's smoothed minimum eigenvalue (feasible for
  /// the eigenvalue constraints).
  Eigen::VectorXd seedPoint() const { return seed_point_; }

  /// Objective to minimise: -x[epigraphIndex()] (that is -s / epigraphScale()).
  double objective(const Eigen::VectorXd& x) const { return -x(epigraphIndex()); }

  /// g(x) and, if `jacobian` is given, dg/dx (dense, constraintCount() x variableCount()).
  void evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* constraints,
                Eigen::MatrixXd* jacobian = nullptr) const;
  /// The same, abandoned (false, outputs unspecified) if `deadline` passes before it is done:
  /// the clock is read once per UAV and step of the horizon.
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* constraints, Eigen::MatrixXd* jacobian,
                const Deadline& deadline) const;

  /// I_j(N) per target (belief order) under the smooth field-of-view weight.
  std::vector<Eigen::Matrix3d> smoothInformation(const Eigen::VectorXd& x) const;

  /// The rolls of `x` as controls[t][i], projected onto the bank limit and, step by step from
  /// the root's roll, onto the exact roll-rate limit (solvers end within a tolerance of bounds).
  std::vector<std::vector<double>> controls(const Eigen::VectorXd& x) const;

 private:
  struct Prediction;
  struct Uninitialised {};
  GeolocationRefinementNlp(const GeolocationPrediction& problem,
                           const RefinementNlpSettings& settings, Uninitialised);
  /// The constructor's work; false if `deadline` passed first.
  bool build(const std::vector<std::vector<double>>& seed_controls, const Deadline& deadline);
  /// False if `deadline` passed before the pass over the horizon was done.
  bool predict(const Eigen::VectorXd& x, Prediction* prediction, bool derivatives,
               const Deadline& deadline) const;

  const GeolocationPrediction& problem_;
  RefinementNlpSettings settings_;
  int robots_ = 0;
  int steps_ = 0;
  int targets_ = 0;
  int constraints_ = 0;
  int rate_rows_ = 0;   ///< First row of the roll-rate block (always 0).
  int minor_rows_ = 0;  ///< First row of the eigenvalue (minor) block.
  /// What a position row bounds: the area's x or y, or the clearance of a zone.
  struct PositionRow {
    int zone = -1;        ///< -1: area x, -2: area y, else the zone's index.
    bool escape = false;  ///< A zone row demanding the distance grow rather than clearance.
  };
  int position_rows_ = 0;                    ///< First row of the position block.
  std::vector<PositionRow> position_kinds_;  ///< Per position row, in row order.
  /// Per (step, UAV, sample) in that order, its first position row; one extra at the end.
  std::vector<int> sample_rows_;
  std::vector<double> zone_radius2_;  ///< rho_z^2 per UAV and zone.
  std::vector<double> target_scale_;  ///< c_j per target.
  double epigraph_scale_ = 1.0;
  Eigen::VectorXd variable_lower_, variable_upper_;
  Eigen::VectorXd constraint_lower_, constraint_upper_;
  std::vector<std::pair<int, int>> structure_;
  Eigen::VectorXd seed_point_;
};

}  // namespace igmpc
