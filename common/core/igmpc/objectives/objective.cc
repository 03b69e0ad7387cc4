// SPDX-License-Identifier: Apache-2.0
#include "igmpc/objectives/objective.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "igmpc/core/error.h"
#include "igmpc/core/symmetric_eigen3.h"

namespace igmpc {

Objective::Objective(Measure measure, MatrixKind kind) : measure_(measure), kind_(kind) {}

std::string measureName(Measure measure) {
  switch (measure) {
    case Measure::kTrace:
      return "trace";
    case Measure::kTracePerRow:
      return "trace_per_row";
    case Measure::kMinEigenvalue:
      return "min_eig";
    case Measure::kMaxEigenvalue:
      return "max_eig";
    case Measure::kLogDeterminant:
      return "log_det";
  }
  return "unknown";
}

bool hasPlateaus(const Objective& objective) {
  return objective.kind() == MatrixKind::kInformation &&
         (objective.measure() == Measure::kMinEigenvalue ||
          objective.measure() == Measure::kMaxEigenvalue);
}

Measure parseMeasure(const std::string& text) {
  for (Measure m : {Measure::kTrace, Measure::kTracePerRow, Measure::kMinEigenvalue,
                    Measure::kMaxEigenvalue, Measure::kLogDeterminant}) {
    if (measureName(m) == text) return m;
  }
  throw InvalidArgument("unknown objective measure '" + text +
                        "': expected trace, trace_per_row, min_eig, max_eig or log_det");
}

std::string Objective::name() const {
  return measureName(measure_) +
         (kind_ == MatrixKind::kInformation ? "(information)" : "(covariance)");
}

namespace {

/// Ascending eigenvalues; 3x3 blocks (one per geolocation target, evaluated at every node of the
/// planning tree) in closed form.
template <typename Block>
auto eigenvalues(const Block& block) {
  if constexpr (std::is_same_v<Block, Eigen::Matrix3d>) {
    return symmetricEigenvalues3(block);
  } else {
    return Eigen::VectorXd(
        Eigen::SelfAdjointEigenSolver<Block>(block, Eigen::EigenvaluesOnly).eigenvalues());
  }
}

}  // namespace

template <typename Block>
double Objective::combine(std::span<const Block> blocks) const {
  double total = 0.0;
  double rows = 0.0;
  double extreme = measure_ == Measure::kMinEigenvalue ? std::numeric_limits<double>::infinity()
                                                       : -std::numeric_limits<double>::infinity();
  for (const Block& block : blocks) {
    rows += static_cast<double>(block.rows());
    switch (measure_) {
      case Measure::kTrace:
      case Measure::kTracePerRow:
        total += block.trace();
        break;
      case Measure::kMinEigenvalue:
        extreme = std::min(extreme, eigenvalues(block)(0));
        break;
      case Measure::kMaxEigenvalue:
        extreme = std::max(extreme, eigenvalues(block)(block.rows() - 1));
        break;
      case Measure::kLogDeterminant: {
        Eigen::LDLT<Block> factor(block);
        const auto diagonal = factor.vectorD();
        for (int i = 0; i < diagonal.size(); ++i) {
          total +=
              diagonal(i) > 0.0 ? std::log(diagonal(i)) : -std::numeric_limits<double>::infinity();
        }
        break;
      }
    }
  }
  switch (measure_) {
    case Measure::kTracePerRow:
      return rows > 0.0 ? total / rows : 0.0;
    case Measure::kMinEigenvalue:
    case Measure::kMaxEigenvalue:
      return blocks.empty() ? 0.0 : extreme;
    default:
      return total;
  }
}

double Objective::value(std::span<const Eigen::MatrixXd> blocks) const {
  return combine<Eigen::MatrixXd>(blocks);
}

double Objective::value(const Eigen::MatrixXd& matrix) const {
  return combine<Eigen::MatrixXd>(std::span<const Eigen::MatrixXd>(&matrix, 1));
}

double Objective::value(std::span<const Eigen::Matrix3d> blocks) const {
  return combine<Eigen::Matrix3d>(blocks);
}

}  // namespace igmpc
