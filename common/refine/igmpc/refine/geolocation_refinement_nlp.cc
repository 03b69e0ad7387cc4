// SPDX-License-Identifier: Apache-2.0
#include "igmpc/refine/geolocation_refinement_nlp.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "igmpc/core/error.h"

namespace igmpc {
namespace {

/// Derivatives with respect to one step's (x, y, heading, roll).
using StepScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;
/// Derivatives with respect to the six unique entries of a symmetric 3x3 and s.
using MinorScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 7, 1>>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Area sides beyond this magnitude [m] are treated as absent (WorkingArea's default is 1e18).
constexpr double kUnboundedSide = 1e15;
/// Below this exponent the field-of-view weight (< 5e-18) and its slope are dropped.
constexpr double kNegligibleExponent = -40.0;
/// Row and column of the six unique entries of a symmetric 3x3, in the order they are stored.
constexpr int kEntryRow[6] = {0, 0, 0, 1, 1, 2};
constexpr int kEntryColumn[6] = {0, 1, 2, 1, 2, 2};

using Entries = Eigen::Matrix<double, 6, 1>;

Entries uniqueEntries(const Eigen::Matrix3d& matrix) {
  Entries entries;
  for (int e = 0; e < 6; ++e) entries(e) = matrix(kEntryRow[e], kEntryColumn[e]);
  return entries;
}

Eigen::Matrix3d symmetricFromEntries(const Entries& entries) {
  Eigen::Matrix3d matrix;
  for (int e = 0; e < 6; ++e) {
    matrix(kEntryRow[e], kEntryColumn[e]) = entries(e);
    matrix(kEntryColumn[e], kEntryRow[e]) = entries(e);
  }
  return matrix;
}

bool finiteSide(double value) { return std::abs(value) < kUnboundedSide; }

}  // namespace

std::string RefinementNlpSettings::validate() const {
  if (!(field_of_view_softness > 0.0 && field_of_view_softness < 0.5)) {
    return "field_of_view_softness must be in (0, 0.5) rad";
  }
  if (!(field_of_view_margin >= 0.0 && field_of_view_margin < 0.2)) {
    return "field_of_view_margin must be in [0, 0.2) rad";
  }
  if (!(zone_margin >= 0.0 && std::isfinite(zone_margin))) {
    return "zone_margin must be finite and >= 0 m";
  }
  if (!(area_margin >= 0.0 && std::isfinite(area_margin))) {
    return "area_margin must be finite and >= 0 m";
  }
  if (!(rate_margin >= 0.0 && rate_margin < 0.1)) return "rate_margin must be in [0, 0.1) rad";
  if (!(escape_margin >= 0.0 && escape_margin < 0.1)) return "escape_margin must be in [0, 0.1)";
  return "";
}

/// Everything one pass over the horizon produces.
struct GeolocationRefinementNlp::Prediction {
  Eigen::VectorXd constraints;
  Eigen::MatrixXd jacobian;          ///< Only when derivatives are asked for.
  std::vector<Entries> information;  ///< I_j(N), unique entries.
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> information_jacobian;
};

GeolocationRefinementNlp::GeolocationRefinementNlp(
    const GeolocationPrediction& problem, const std::vector<std::vector<double>>& seed_controls,
    const RefinementNlpSettings& settings)
    : GeolocationRefinementNlp(problem, settings, Uninitialised{}) {
  build(seed_controls, Deadline::never());
}

GeolocationRefinementNlp::GeolocationRefinementNlp(const GeolocationPrediction& problem,
                                                   const RefinementNlpSettings& settings,
                                                   Uninitialised)
    : problem_(problem), settings_(settings) {}

std::optional<GeolocationRefinementNlp> GeolocationRefinementNlp::create(
    const GeolocationPrediction& problem, const std::vector<std::vector<double>>& seed_controls,
    const RefinementNlpSettings& settings, const Deadline& deadline) {
  GeolocationRefinementNlp nlp(problem, settings, Uninitialised{});
  if (!nlp.build(seed_controls, deadline)) return std::nullopt;
  return nlp;
}

bool GeolocationRefinementNlp::build(const std::vector<std::vector<double>>& seed_controls,
                                     const Deadline& deadline) {
  const GeolocationPrediction& problem = problem_;
  const RefinementNlpSettings& settings = settings_;
  if (const std::string error = settings.validate(); !error.empty()) {
    throw InvalidArgument("RefinementNlpSettings: " + error);
  }
  robots_ = problem.robotCount();
  steps_ = static_cast<int>(seed_controls.size());
  targets_ = problem.targetCount();
  if (steps_ == 0) throw InvalidArgument("GeolocationRefinementNlp: seed controls expected");
  if (targets_ == 0) throw InvalidArgument("GeolocationRefinementNlp: a target expected");
  for (const std::vector<double>& joint : seed_controls) {
    if (static_cast<int>(joint.size()) != robots_) {
      throw InvalidArgument("GeolocationRefinementNlp: one seed control per UAV and step expected");
    }
  }
  for (const PlanningUav& uav : problem.uavs()) {
    if (!(uav.camera.parameters().half_field_of_view - settings.field_of_view_margin > 0.01)) {
      throw InvalidArgument(
          "RefinementNlpSettings: field_of_view_margin must leave every camera a half field of "
          "view above 0.01 rad");
    }
  }
  if (deadline.passed()) return false;
  const int variables = variableCount();
  const SafeRegion& region = problem.safeRegion();
  const WorkingArea& area = region.area();
  const int zones = static_cast<int>(region.zones().size());
  const int samples = problem.arcSamples();

  // Variable bounds: the bank limit, and at t = 0 the rate limit from the root's roll.
  variable_lower_.resize(variables);
  variable_upper_.resize(variables);
  for (int t = 0; t < steps_; ++t) {
    for (int i = 0; i < robots_; ++i) {
      const UavParameters& limits = problem.uavs()[i].model.parameters();
      double lower = -limits.bank_limit;
      double upper = limits.bank_limit;
      if (t == 0 && std::isfinite(limits.roll_rate_limit)) {
        const double roll = problem.root().poses[i].roll;
        const double rate = std::max(limits.roll_rate_limit - settings.rate_margin, 0.0);
        // An empty intersection means the root already breaks a limit: keep the bank interval
        // and let the exact rollout reject the result.
        if (std::max(lower, roll - rate) <= std::min(upper, roll + rate)) {
          lower = std::max(lower, roll - rate);
          upper = std::min(upper, roll + rate);
        }
      }
      variable_lower_(rollIndex(t, i)) = lower;
      variable_upper_(rollIndex(t, i)) = upper;
    }
  }
  variable_lower_(epigraphIndex()) = -kInfinity;
  variable_upper_(epigraphIndex()) = kInfinity;

  // Rows and their bounds.
  std::vector<double> lower_bounds, upper_bounds;
  rate_rows_ = 0;
  for (int t = 1; t < steps_; ++t) {
    for (int i = 0; i < robots_; ++i) {
      const double limit = problem.uavs()[i].model.parameters().roll_rate_limit;
      if (!std::isfinite(limit)) continue;
      const double rate = std::max(limit - settings.rate_margin, 0.0);
      structure_.emplace_back(static_cast<int>(lower_bounds.size()), rollIndex(t - 1, i));
      structure_.emplace_back(static_cast<int>(lower_bounds.size()), rollIndex(t, i));
      lower_bounds.push_back(-rate);
      upper_bounds.push_back(rate);
    }
  }
  minor_rows_ = static_cast<int>(lower_bounds.size());
  for (int row = 0; row < 3 * targets_; ++row) {
    for (int v = 0; v < variables; ++v) structure_.emplace_back(minor_rows_ + row, v);
    lower_bounds.push_back(0.0);
    upper_bounds.push_back(kInfinity);
  }
  position_rows_ = static_cast<int>(lower_bounds.size());
  for (int i = 0; i < robots_; ++i) {
    const UavParameters& parameters = problem.uavs()[i].model.parameters();
    const double chord = parameters.speed * problem.stepSeconds() / samples;
    for (const NoGoZone& zone : region.zones()) {
      const double radius = zone.radius + settings.zone_margin;
      zone_radius2_.push_back(radius * radius + 0.25 * chord * chord);
    }
  }
  // Per UAV and zone: the first (step, UAV, sample) index from which clearance is demanded. A
  // zone within rho of the root demands escape rows until the seed's path is outside rho.
  std::vector<int> escape_until(robots_ * zones, 0);
  for (int i = 0; i < robots_; ++i) {
    const UavPose& root = problem.root().poses[i];
    const double speed = problem.uavs()[i].model.parameters().speed;
    for (int z = 0; z < zones; ++z) {
      const Eigen::Vector2d& centre = region.zones()[z].centre;
      const double radius2 = zone_radius2_[i * zones + z];
      if ((Eigen::Vector2d(root.x, root.y) - centre).squaredNorm() >= radius2) continue;
      double x = root.x, y = root.y, heading = root.heading;
      int& until = escape_until[i * zones + z];
      until = steps_ * robots_ * samples;  // the seed never leaves: escape rows throughout
      bool left = false;
      for (int t = 0; t < steps_ && !left; ++t) {
        double next_x = x, next_y = y, next_heading = heading;
        for (int a = 1; a <= samples && !left; ++a) {
          integrateCoordinatedTurn(x, y, heading, seed_controls[t][i], speed,
                                   problem.stepSeconds() * a / samples, &next_x, &next_y,
                                   &next_heading);
          if ((Eigen::Vector2d(next_x, next_y) - centre).squaredNorm() >= radius2) {
            until = (t * robots_ + i) * samples + (a - 1);
            left = true;
          }
        }
        x = next_x;
        y = next_y;
        heading = next_heading;
      }
    }
  }
  auto addPositionRow = [&](int step, int robot, PositionRow kind, double lower, double upper) {
    const int row = static_cast<int>(lower_bounds.size());
    for (int past = 0; past <= step; ++past) structure_.emplace_back(row, rollIndex(past, robot));
    position_kinds_.push_back(kind);
    lower_bounds.push_back(lower);
    upper_bounds.push_back(upper);
  };
  for (int t = 0; t < steps_; ++t) {
    for (int i = 0; i < robots_; ++i) {
      if (deadline.passed()) return false;
      const UavPose& root = problem.root().poses[i];
      const double speed = problem.uavs()[i].model.parameters().speed;
      for (int a = 1; a <= samples; ++a) {
        sample_rows_.push_back(static_cast<int>(lower_bounds.size()) - position_rows_);
        const double reach = speed * problem.stepSeconds() * (t + static_cast<double>(a) / samples);
        const double x_lower = area.min_corner.x() + settings.area_margin;
        const double x_upper = area.max_corner.x() - settings.area_margin;
        if ((finiteSide(area.min_corner.x()) && root.x - reach < x_lower) ||
            (finiteSide(area.max_corner.x()) && root.x + reach > x_upper)) {
          addPositionRow(t, i, {-1, false}, finiteSide(area.min_corner.x()) ? x_lower : -kInfinity,
                         finiteSide(area.max_corner.x()) ? x_upper : kInfinity);
        }
        const double y_lower = area.min_corner.y() + settings.area_margin;
        const double y_upper = area.max_corner.y() - settings.area_margin;
        if ((finiteSide(area.min_corner.y()) && root.y - reach < y_lower) ||
            (finiteSide(area.max_corner.y()) && root.y + reach > y_upper)) {
          addPositionRow(t, i, {-2, false}, finiteSide(area.min_corner.y()) ? y_lower : -kInfinity,
                         finiteSide(area.max_corner.y()) ? y_upper : kInfinity);
        }
        for (int z = 0; z < zones; ++z) {
          const int sample = (t * robots_ + i) * samples + (a - 1);
          if (sample < escape_until[i * zones + z]) {
            addPositionRow(t, i, {z, true}, settings.escape_margin, kInfinity);
            continue;
          }
          const double distance =
              (Eigen::Vector2d(root.x, root.y) - region.zones()[z].centre).norm();
          if (distance - reach > std::sqrt(zone_radius2_[i * zones + z])) continue;
          addPositionRow(t, i, {z, false}, 0.0, kInfinity);
        }
      }
    }
  }
  sample_rows_.push_back(static_cast<int>(lower_bounds.size()) - position_rows_);
  constraints_ = static_cast<int>(lower_bounds.size());
  constraint_lower_ = Eigen::Map<const Eigen::VectorXd>(lower_bounds.data(), constraints_);
  constraint_upper_ = Eigen::Map<const Eigen::VectorXd>(upper_bounds.data(), constraints_);

  // Scales from the seed: c_j = trace / 3 and s's unit = the smoothed minimum eigenvalue.
  seed_point_ = Eigen::VectorXd::Zero(variables);
  for (int t = 0; t < steps_; ++t) {
    for (int i = 0; i < robots_; ++i) seed_point_(rollIndex(t, i)) = seed_controls[t][i];
  }
  target_scale_.assign(targets_, 1.0);  // placeholders: the information does not depend on them
  Prediction seed;
  if (!predict(seed_point_, &seed, false, deadline)) return false;
  std::vector<double> scales;
  double smallest = kInfinity;
  for (const Entries& entries : seed.information) {
    const Eigen::Matrix3d information = symmetricFromEntries(entries);
    smallest = std::min(smallest, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
                                      information, Eigen::EigenvaluesOnly)
                                      .eigenvalues()(0));
    scales.push_back(std::max(information.trace() / 3.0, 1e-12));
  }
  target_scale_ = std::move(scales);
  epigraph_scale_ = std::max(std::abs(smallest), 1e-12);
  seed_point_(epigraphIndex()) = (smallest - 1e-3 * std::abs(smallest)) / epigraph_scale_;
  return true;
}

bool GeolocationRefinementNlp::predict(const Eigen::VectorXd& x, Prediction* prediction,
                                       bool derivatives, const Deadline& deadline) const {
  if (x.size() != variableCount()) {
    throw InvalidArgument("GeolocationRefinementNlp: " + std::to_string(variableCount()) +
                          " variables expected, got " + std::to_string(x.size()));
  }
  const int variables = variableCount();
  const SafeRegion& region = problem_.safeRegion();
  const int zones = static_cast<int>(region.zones().size());
  const int samples = problem_.arcSamples();
  const double dt = problem_.stepSeconds();
  Eigen::VectorXd& g = prediction->constraints;
  Eigen::MatrixXd& J = prediction->jacobian;
  g.setZero(constraints_);
  if (derivatives) J.setZero(constraints_, variables);
  prediction->information.clear();
  prediction->information_jacobian.clear();
  for (const Eigen::Matrix3d& information : problem_.root().information) {
    prediction->information.push_back(uniqueEntries(information));
    prediction->information_jacobian.push_back(
        Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, derivatives ? variables : 0));
  }

  // 1. Roll rate (linear).
  int row = rate_rows_;
  for (int t = 1; t < steps_; ++t) {
    for (int i = 0; i < robots_; ++i) {
      if (!std::isfinite(problem_.uavs()[i].model.parameters().roll_rate_limit)) continue;
      g(row) = x(rollIndex(t, i)) - x(rollIndex(t - 1, i));
      if (derivatives) {
        J(row, rollIndex(t, i)) = 1.0;
        J(row, rollIndex(t - 1, i)) = -1.0;
      }
      ++row;
    }
  }

  // 3. Positions, and the information they gather (eq. 26), UAV by UAV.
  for (int i = 0; i < robots_; ++i) {
    const PlanningUav& uav = problem_.uavs()[i];
    const double speed = uav.model.parameters().speed;
    const double altitude = problem_.root().poses[i].altitude;
    const CameraParameters& camera = uav.camera.parameters();
    const double half = camera.half_field_of_view - settings_.field_of_view_margin;
    const double cos_half = std::cos(half);
    const double weight_scale = 1.0 / (std::sin(half) * settings_.field_of_view_softness);
    const Eigen::Matrix<StepScalar, 2, 2> noise_information =
        uav.camera.noiseInformation().cast<StepScalar>();
    double pose_x = problem_.root().poses[i].x;
    double pose_y = problem_.root().poses[i].y;
    double heading = problem_.root().poses[i].heading;
    // d(x, y, heading) of the pose at the start of step t / d(all variables).
    Eigen::Matrix<double, 3, Eigen::Dynamic> pose_jacobian =
        Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, derivatives ? variables : 0);
    Eigen::Matrix<double, 3, Eigen::Dynamic> chained(3, derivatives ? variables : 0);
    // The previous arc sample (the root at first) and its derivative, for the escape rows.
    Eigen::Vector2d previous_point(pose_x, pose_y);
    Eigen::Matrix<double, 2, Eigen::Dynamic> previous_chained =
        Eigen::Matrix<double, 2, Eigen::Dynamic>::Zero(2, derivatives ? variables : 0);

    for (int t = 0; t < steps_; ++t) {
      if (deadline.passed()) return false;
      const int column = rollIndex(t, i);
      const double roll = x(column);
      const StepScalar start_x(pose_x, 4, 0), start_y(pose_y, 4, 1), start_heading(heading, 4, 2),
          command(roll, 4, 3);
      StepScalar next_x = start_x, next_y = start_y, next_heading = start_heading;
      for (int a = 1; a <= samples; ++a) {
        integrateCoordinatedTurn(start_x, start_y, start_heading, command, speed, dt * a / samples,
                                 &next_x, &next_y, &next_heading);
        // d(x, y, heading) of this sample / d(all variables).
        if (derivatives) {
          for (int k = 0; k < 3; ++k) {
            const StepScalar& value = k == 0 ? next_x : (k == 1 ? next_y : next_heading);
            chained.row(k) = value.derivatives().head<3>().transpose() * pose_jacobian;
            chained(k, column) += value.derivatives()(3);
          }
        }
        const int sample = (t * robots_ + i) * samples + (a - 1);
        const Eigen::Vector2d point(next_x.value(), next_y.value());
        for (int k = sample_rows_[sample]; k < sample_rows_[sample + 1]; ++k) {
          const int position_row = position_rows_ + k;
          const PositionRow& kind = position_kinds_[k];
          if (kind.zone < 0) {
            const int axis = kind.zone == -1 ? 0 : 1;
            g(position_row) = point(axis);
            if (derivatives) J.row(position_row) = chained.row(axis);
            continue;
          }
          const Eigen::Vector2d offset = point - region.zones()[kind.zone].centre;
          const double radius2 = zone_radius2_[i * zones + kind.zone];
          if (kind.escape) {
            const Eigen::Vector2d previous_offset =
                previous_point - region.zones()[kind.zone].centre;
            g(position_row) = (offset.squaredNorm() - previous_offset.squaredNorm()) / radius2;
            if (derivatives) {
              J.row(position_row) =
                  (2.0 / radius2) * (offset.x() * chained.row(0) + offset.y() * chained.row(1) -
                                     previous_offset.x() * previous_chained.row(0) -
                                     previous_offset.y() * previous_chained.row(1));
            }
            continue;
          }
          g(position_row) = offset.squaredNorm() / radius2 - 1.0;
          if (derivatives) {
            J.row(position_row) =
                (2.0 / radius2) * (offset.x() * chained.row(0) + offset.y() * chained.row(1));
          }
        }
        previous_point = point;
        if (derivatives) previous_chained = chained.topRows<2>();
      }
      pose_x = next_x.value();
      pose_y = next_y.value();
      heading = next_heading.value();
      if (derivatives) pose_jacobian = chained;

      // The observation from the new pose, which carries the commanded roll.
      for (int j = 0; j < targets_; ++j) {
        const Eigen::Vector3d& estimate = problem_.estimates()[j];
        const Eigen::Vector3d sight = estimate - Eigen::Vector3d(pose_x, pose_y, altitude);
        const double cosine =
            cameraAxes(heading, roll).row(0).dot(sight) / std::max(sight.norm(), 1e-9);
        if ((cosine - cos_half) * weight_scale < kNegligibleExponent) continue;
        const StepScalar at_x(pose_x, 4, 0), at_y(pose_y, 4, 1), at_heading(heading, 4, 2),
            at_roll(roll, 4, 3);
        const Eigen::Matrix<StepScalar, 3, 3> axes = cameraAxes(at_heading, at_roll);
        const Eigen::Matrix<StepScalar, 3, 1> line_of_sight(StepScalar(estimate.x()) - at_x,
                                                            StepScalar(estimate.y()) - at_y,
                                                            StepScalar(estimate.z() - altitude));
        using std::exp;
        using std::sqrt;
        const StepScalar along = axes.row(0).dot(line_of_sight) / sqrt(line_of_sight.squaredNorm());
        const StepScalar weight = 1.0 / (1.0 + exp(-(along - cos_half) * weight_scale));
        Eigen::Matrix<StepScalar, 2, 3> H;
        bearingElevation<StepScalar>(axes, line_of_sight, &H);
        const Eigen::Matrix<StepScalar, 3, 3> gain =
            weight * (H.transpose() * noise_information * H);
        for (int e = 0; e < 6; ++e) {
          const StepScalar& entry = gain(kEntryRow[e], kEntryColumn[e]);
          prediction->information[j](e) += entry.value();
          if (derivatives) {
            auto target_row = prediction->information_jacobian[j].row(e);
            target_row += entry.derivatives().head<3>().transpose() * pose_jacobian;
            target_row(column) += entry.derivatives()(3);
          }
        }
      }
    }
  }

  // 2. Leading principal minors of (I_j(N) - s I3) / c_j.
  const double s = epigraph_scale_ * x(epigraphIndex());
  for (int j = 0; j < targets_; ++j) {
    std::array<MinorScalar, 6> entries;
    for (int e = 0; e < 6; ++e) entries[e] = MinorScalar(prediction->information[j](e), 7, e);
    const MinorScalar epigraph(s, 7, 6);
    const double inverse_scale = 1.0 / target_scale_[j];
    const MinorScalar m00 = (entries[0] - epigraph) * inverse_scale;
    const MinorScalar m01 = entries[1] * inverse_scale;
    const MinorScalar m02 = entries[2] * inverse_scale;
    const MinorScalar m11 = (entries[3] - epigraph) * inverse_scale;
    const MinorScalar m12 = entries[4] * inverse_scale;
    const MinorScalar m22 = (entries[5] - epigraph) * inverse_scale;
    const MinorScalar first = m00;
    const MinorScalar second = m00 * m11 - m01 * m01;
    const MinorScalar third = m00 * (m11 * m22 - m12 * m12) - m01 * (m01 * m22 - m12 * m02) +
                              m02 * (m01 * m12 - m11 * m02);
    const MinorScalar* minors[3] = {&first, &second, &third};
    for (int k = 0; k < 3; ++k) {
      const int minor_row = minor_rows_ + 3 * j + k;
      g(minor_row) = minors[k]->value();
      if (derivatives) {
        J.row(minor_row) =
            minors[k]->derivatives().head<6>().transpose() * prediction->information_jacobian[j];
        J(minor_row, epigraphIndex()) += minors[k]->derivatives()(6) * epigraph_scale_;
      }
    }
  }
  return true;
}

void GeolocationRefinementNlp::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* constraints,
                                        Eigen::MatrixXd* jacobian) const {
  evaluate(x, constraints, jacobian, Deadline::never());
}

bool GeolocationRefinementNlp::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* constraints,
                                        Eigen::MatrixXd* jacobian, const Deadline& deadline) const {
  Prediction prediction;
  if (!predict(x, &prediction, jacobian != nullptr, deadline)) return false;
  if (constraints != nullptr) *constraints = std::move(prediction.constraints);
  if (jacobian != nullptr) *jacobian = std::move(prediction.jacobian);
  return true;
}

std::vector<Eigen::Matrix3d> GeolocationRefinementNlp::smoothInformation(
    const Eigen::VectorXd& x) const {
  Prediction prediction;
  predict(x, &prediction, false, Deadline::never());
  std::vector<Eigen::Matrix3d> information;
  for (const Entries& entries : prediction.information) {
    information.push_back(symmetricFromEntries(entries));
  }
  return information;
}

std::vector<std::vector<double>> GeolocationRefinementNlp::controls(
    const Eigen::VectorXd& x) const {
  if (x.size() != variableCount()) {
    throw InvalidArgument("GeolocationRefinementNlp::controls: " + std::to_string(variableCount()) +
                          " variables expected");
  }
  std::vector<std::vector<double>> result(steps_, std::vector<double>(robots_));
  for (int i = 0; i < robots_; ++i) {
    const UavParameters& limits = problem_.uavs()[i].model.parameters();
    double previous = problem_.root().poses[i].roll;
    for (int t = 0; t < steps_; ++t) {
      double lower = -limits.bank_limit;
      double upper = limits.bank_limit;
      if (std::isfinite(limits.roll_rate_limit) &&
          std::max(lower, previous - limits.roll_rate_limit) <=
              std::min(upper, previous + limits.roll_rate_limit)) {
        lower = std::max(lower, previous - limits.roll_rate_limit);
        upper = std::min(upper, previous + limits.roll_rate_limit);
      }
      result[t][i] = std::clamp(x(rollIndex(t, i)), lower, upper);
      previous = result[t][i];
    }
  }
  return result;
}

}  // namespace igmpc
