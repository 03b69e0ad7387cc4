// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>

namespace igmpc {

/// Which matrix an objective reads: kCovariance (its measure is minimised) or kInformation, the
/// inverse covariance (its measure is maximised).
enum class MatrixKind { kCovariance, kInformation };

/// What a measure of uncertainty computes (Section 2.3).
enum class Measure {
  kTrace,           ///< trace (eq. 19).
  kTracePerRow,     ///< trace / rows: the Trc figure of Table 1.
  kMinEigenvalue,   ///< smallest eigenvalue (eq. 20 on information).
  kMaxEigenvalue,   ///< largest eigenvalue.
  kLogDeterminant,  ///< log det.
};

/// A scalar measure of a covariance or information matrix, given as diagonal blocks (a full
/// matrix is one block; the geolocation information of eq. 15 is one 3x3 block per target).
/// Sense: a covariance measure is minimised, an information measure maximised; `score()` turns
/// either into "higher is better" for the planners.
class Objective {
 public:
  /// The objective computing `measure` of a matrix of kind `kind`.
  Objective(Measure measure, MatrixKind kind);

  /// What it computes.
  Measure measure() const { return measure_; }
  /// Which matrix it reads.
  MatrixKind kind() const { return kind_; }
  /// True for an information measure (maximised), false for a covariance one (minimised).
  bool maximised() const { return kind_ == MatrixKind::kInformation; }
  /// For example "min_eig(information)".
  std::string name() const;

  /// The measure of blockdiag(blocks). Each block must be square and symmetric.
  double value(std::span<const Eigen::MatrixXd> blocks) const;
  /// The measure of one full matrix (one block).
  double value(const Eigen::MatrixXd& matrix) const;
  /// The measure of blockdiag(blocks) for 3x3 blocks, without heap allocation.
  double value(std::span<const Eigen::Matrix3d> blocks) const;

  /// value() if maximised, -value() if minimised.
  double score(double value) const { return maximised() ? value : -value; }

 private:
  template <typename Block>
  double combine(std::span<const Block> blocks) const;

  Measure measure_;
  MatrixKind kind_;
};

/// True for the objectives that are flat wherever their extreme block cannot change: min and max
/// eig of information. While several targets tie for the smallest eigenvalue (equal priors) no
/// plan that misses one of them raises min eig, so the planners break such ties.
bool hasPlateaus(const Objective& objective);

/// Parses "trace", "trace_per_row", "min_eig", "max_eig", "log_det"; throws InvalidArgument.
Measure parseMeasure(const std::string& text);
/// The name parseMeasure reads: "trace", "trace_per_row", "min_eig", "max_eig", "log_det".
std::string measureName(Measure measure);

}  // namespace igmpc
