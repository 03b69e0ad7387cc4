// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/path_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/report/axis_ticks.h"
#include "igmpc/report/flown_arc.h"
#include "igmpc/report/number_format.h"
#include "igmpc/report/plot_bounds.h"
#include "igmpc/report/svg_writer.h"
#include "igmpc/report/target_uncertainty.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/report/uncertainty_ellipse.h"

namespace igmpc::report {
namespace {

using PixelPath = std::vector<std::pair<double, double>>;

// Colours: robots from a palette without the zones' green; estimates and their ellipses purple.
const std::vector<std::string>& robotPalette() {
  static const std::vector<std::string> palette = {"#0072B2", "#D55E00", "#E69F00", "#56B4E9",
                                                   "#000000", "#8C564B", "#CC79A7"};
  return palette;
}
constexpr const char* kEstimateColour = "#6A3D9A";
constexpr const char* kZoneColour = "#009E73";
constexpr const char* kIntermediateZoneDash = "1.5 3";
constexpr const char* kAreaColour = "#555555";
constexpr const char* kTruthColour = "#000000";

constexpr double kLeftMargin = 66.0;
constexpr double kTopMargin = 60.0;
constexpr double kBottomMargin = 50.0;
constexpr double kLegendGap = 18.0;
constexpr double kRightMargin = 12.0;
constexpr double kTickFont = 11.0;
constexpr double kLabelFont = 13.0;

bool isGeolocation(const MissionRecord& record) { return record.mission == "geolocation"; }

std::vector<std::pair<double, double>> planarPoints(const std::vector<std::vector<double>>& poses,
                                                    RobotId robot, const char* what) {
  std::vector<std::pair<double, double>> points;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (poses[k].size() < 2) {
      throw InvalidArgument("pathFigureSvg: robot " + std::to_string(robot.value) + " " + what +
                            " pose " + std::to_string(k) + " has " +
                            std::to_string(poses[k].size()) + " numbers; expected at least (x, y)");
    }
    if (std::isfinite(poses[k][0]) && std::isfinite(poses[k][1])) {
      points.emplace_back(poses[k][0], poses[k][1]);
    }
  }
  return points;
}

void checkTruth(const TargetTrack& target) {
  if (target.truth.size() < 2) {
    throw InvalidArgument("pathFigureSvg: target " + std::to_string(target.id.value) +
                          " has a truth of " + std::to_string(target.truth.size()) +
                          " numbers; expected at least (x, y)");
  }
}

bool finiteArea(const MissionRecord& record) {
  const double limit = 1e15;
  const double values[] = {record.area_min_x, record.area_min_y, record.area_max_x,
                           record.area_max_y};
  for (double value : values) {
    if (!std::isfinite(value) || std::abs(value) >= limit) return false;
  }
  return record.area_max_x > record.area_min_x && record.area_max_y > record.area_min_y;
}

/// Bounds of everything but zones and the area: paths, truths and final estimates.
PlotBounds coreBounds(const MissionRecord& record) {
  PlotBounds bounds;
  for (const RobotTrack& robot : record.robots) {
    for (const auto& [x, y] : planarPoints(robot.poses, robot.id, "true")) bounds.include(x, y);
    for (const auto& [x, y] : planarPoints(robot.estimated_poses, robot.id, "estimated")) {
      bounds.include(x, y);
    }
  }
  for (const TargetTrack& target : record.targets) {
    checkTruth(target);
    bounds.include(target.truth[0], target.truth[1]);
    if (const std::optional<std::vector<double>> estimate = finalEstimate(target);
        estimate && estimate->size() >= 2) {
      bounds.include((*estimate)[0], (*estimate)[1]);
    }
  }
  return bounds;
}

/// Points `distance` [px] apart along `path` (arc length), each with the direction of travel
/// there, for the arrowheads.
std::vector<std::pair<std::pair<double, double>, double>> arrowPlaces(const PixelPath& path,
                                                                      double spacing) {
  std::vector<std::pair<std::pair<double, double>, double>> places;
  double travelled = 0.0;
  double next = spacing;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double dx = path[i].first - path[i - 1].first;
    const double dy = path[i].second - path[i - 1].second;
    const double length = std::hypot(dx, dy);
    if (length <= 0.0) continue;
    while (travelled + length >= next) {
      const double t = (next - travelled) / length;
      places.push_back(
          {{path[i - 1].first + t * dx, path[i - 1].second + t * dy}, std::atan2(dy, dx)});
      next += spacing;
    }
    travelled += length;
  }
  return places;
}

double pathLength(const PixelPath& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    total += std::hypot(path[i].first - path[i - 1].first, path[i].second - path[i - 1].second);
  }
  return total;
}

/// Heading of the last segment of non-zero length, if any.
std::optional<double> finalDirection(const PixelPath& path) {
  for (std::size_t i = path.size(); i-- > 1;) {
    const double dx = path[i].first - path[i - 1].first;
    const double dy = path[i].second - path[i - 1].second;
    if (std::hypot(dx, dy) > 1e-6) return std::atan2(dy, dx);
  }
  return std::nullopt;
}

void drawArrowhead(SvgWriter& svg, double x, double y, double direction, const std::string& colour,
                   double length) {
  const double c = std::cos(direction), s = std::sin(direction);
  const double half_width = 0.45 * length;
  // Tip at (x, y) + half the length ahead, so the arrowhead sits centred on the path point.
  const double tip_x = x + 0.5 * length * c, tip_y = y + 0.5 * length * s;
  const double back_x = tip_x - length * c, back_y = tip_y - length * s;
  svg.polygon({{tip_x, tip_y},
               {back_x - half_width * s, back_y + half_width * c},
               {back_x + 0.3 * length * c, back_y + 0.3 * length * s},
               {back_x + half_width * s, back_y - half_width * c}},
              "class=\"direction-arrow\" fill=\"" + colour + "\" stroke=\"none\"");
}

std::string robotName(const MissionRecord& record, RobotId id) {
  return (isGeolocation(record) ? "UAV " : "robot ") + std::to_string(id.value);
}

std::string targetPrefix(const MissionRecord& record) { return isGeolocation(record) ? "T" : "F"; }

}  // namespace

int pathStepTickInterval(int steps) {
  constexpr int kMostTicks = 8;
  for (int decade = 1;; decade *= 10) {
    for (int factor : {1, 2, 5}) {
      if (static_cast<long long>(factor) * decade * kMostTicks >= steps) return factor * decade;
    }
    if (decade > 100'000'000) return 1'000'000'000;
  }
}

PathFigureView pathFigureView(const MissionRecord& record, const PathFigureLayout& layout) {
  const PlotBounds core = coreBounds(record);
  const double core_size = std::max({core.width(), core.height(), layout.minimum_margin});
  PlotBounds bounds = core;
  std::vector<const std::vector<ZoneRecord>*> all_zones{&record.initial_zones, &record.final_zones};
  for (const ZonesAtStep& at_step : record.intermediate_zones) all_zones.push_back(&at_step.zones);
  for (const auto* zones : all_zones) {
    for (const ZoneRecord& zone : *zones) {
      if (2.0 * zone.radius <= layout.zone_size_factor * core_size || core.empty()) {
        bounds.includeDisc(zone.centre_x, zone.centre_y, zone.radius);
      } else {
        bounds.include(zone.centre_x, zone.centre_y);
      }
    }
  }
  PathFigureView view;
  if (finiteArea(record)) {
    const double width = record.area_max_x - record.area_min_x;
    const double height = record.area_max_y - record.area_min_y;
    const double limit = layout.area_size_factor * std::max(core_size, bounds.width());
    if (core.empty() || (width <= limit && height <= limit)) {
      view.shows_area = true;
      bounds.include(record.area_min_x, record.area_min_y);
      bounds.include(record.area_max_x, record.area_max_y);
    }
  }
  const PlotBounds padded = bounds.padded(layout.margin_fraction, layout.minimum_margin);
  view.min_x = padded.min_x;
  view.min_y = padded.min_y;
  view.max_x = padded.max_x;
  view.max_y = padded.max_y;
  return view;
}

namespace {

// Insets: one square per target with an ellipse, at the target's own scale, below the top view.
constexpr double kInsetSize = 150.0;  // [px]
constexpr double kInsetGap = 18.0;    // [px], also room for the inset's title
constexpr std::size_t kMostInsets = 12;
// The ellipse's semi-major axis spans this fraction of the inset's half-size.
constexpr double kInsetEllipseFill = 0.6;

struct TargetEllipse {
  const TargetTrack* target;
  UncertaintyEllipse ellipse;
};

std::vector<TargetEllipse> targetEllipses(const MissionRecord& record) {
  std::vector<TargetEllipse> ellipses;
  for (const TargetTrack& target : record.targets) {
    const std::optional<std::vector<double>> estimate = finalEstimate(target);
    if (!estimate || estimate->size() < 2 || target.final_matrix.empty()) continue;
    const std::optional<Eigen::Matrix2d> covariance =
        horizontalCovariance(target, record.matrix_kind);
    if (!covariance) continue;
    ellipses.push_back(
        {&target, UncertaintyEllipse::fromCovariance(
                      Eigen::Vector2d((*estimate)[0], (*estimate)[1]), *covariance)});
  }
  return ellipses;
}

// The longest 1, 2 or 5 x 10^k not above `limit` (> 0).
double niceLengthBelow(double limit) {
  const double decade = std::pow(10.0, std::floor(std::log10(limit)));
  for (double factor : {5.0, 2.0, 1.0}) {
    if (factor * decade <= limit) return factor * decade;
  }
  return decade;
}

// A target's 95% ellipse at (cx, cy) [px], semi-axes (rx, ry) [px], in the estimate's colour;
// `css_class` "uncertainty-ellipse" (top view) or "inset-ellipse".
void drawTargetEllipse(SvgWriter& svg, const char* css_class, const TargetEllipse& item, double cx,
                       double cy, double rx, double ry) {
  svg.ellipse(cx, cy, rx, ry, -item.ellipse.angle * 180.0 / std::numbers::pi,
              std::string("class=\"") + css_class + "\" fill=\"" + kEstimateColour +
                  "\" fill-opacity=\"0.10\" stroke=\"" + kEstimateColour +
                  "\" stroke-width=\"1.3\"" +
                  attribute("data-target", std::to_string(item.target->id.value)));
}

// One inset at (left, top): the target's ellipse at its own scale, its estimate, its truth if it
// falls inside, and a scale bar in metres.
void drawEllipseInset(SvgWriter& svg, const MissionRecord& record, const TargetEllipse& item,
                      double left, double top) {
  const UncertaintyEllipse& ellipse = item.ellipse;
  const double half = kInsetSize / 2.0;
  const double scale = kInsetEllipseFill * half / std::max(ellipse.semi_major, 1e-9);  // px/m
  const double cx = left + half, cy = top + half;
  auto ix = [&](double x) { return cx + (x - ellipse.centre.x()) * scale; };
  auto iy = [&](double y) { return cy - (y - ellipse.centre.y()) * scale; };
  const std::string id = std::to_string(item.target->id.value);
  svg.openGroup("class=\"ellipse-inset\"" + attribute("data-target", id));
  svg.text(left, top - 5.0, targetPrefix(record) + id + ": 95% ellipse (x, y)", 10.5, "start");
  svg.rect(left, top, kInsetSize, kInsetSize, "fill=\"#ffffff\" stroke=\"#333333\"");
  svg.openClippedGroup(left, top, kInsetSize, kInsetSize);
  drawTargetEllipse(svg, "inset-ellipse", item, cx, cy, ellipse.semi_major * scale,
                    ellipse.semi_minor * scale);
  drawMarker(svg, MarkerShape::kCross, ix(item.target->truth[0]), iy(item.target->truth[1]), 9.0,
             kTruthColour, true);
  svg.circle(
      cx, cy, 3.2,
      std::string("fill=\"") + kEstimateColour + "\" stroke=\"#ffffff\" stroke-width=\"0.8\"");
  svg.closeGroup();
  // Scale bar, bottom left: a round length of at most a third of the inset.
  const double length = niceLengthBelow(kInsetSize / 3.0 / scale);
  const double bar_left = left + 8.0, bar_y = top + kInsetSize - 10.0;
  svg.multiPath(
      {{{bar_left, bar_y}, {bar_left + length * scale, bar_y}},
       {{bar_left, bar_y - 4.0}, {bar_left, bar_y + 4.0}},
       {{bar_left + length * scale, bar_y - 4.0}, {bar_left + length * scale, bar_y + 4.0}}},
      "class=\"inset-scale\" fill=\"none\" stroke=\"#222222\" stroke-width=\"1.5\"");
  svg.text(bar_left, bar_y - 6.0, formatNumber(length) + " m", 10.5, "start",
           "class=\"inset-scale-label\"");
  svg.closeGroup();
}

// Sub-points of each flown arc that the arrowheads are placed along.
constexpr int kArcSamples = 8;
// An arc bulging less than this from its chord [px] is drawn as a line.
constexpr double kStraightSagitta = 0.05;
constexpr double kStepTickHalfLength = 5.0;  // [px]
constexpr double kStepLabelOffset = 12.0;    // [px] from the path, beside the tick
constexpr double kStepLabelSpacing = 16.0;   // [px]: closer labels (a loiter) are left out

// A robot's true path as drawn: the <path>'s pieces, and points along it for the arrowheads.
struct DrawnPath {
  std::vector<PathSegment> segments;
  PixelPath samples;
};

// Geolocation: each step's flown arc (FlownArc), through every recorded pose. SPLAM: straight
// lines, as its model flies them (UnicycleModel moves along the heading held over the step).
DrawnPath drawnTruePath(const MissionRecord& record, const RobotTrack& robot,
                        const EqualAspectView& view, double left, double top) {
  auto pixel = [&](const Eigen::Vector2d& point) {
    return std::pair{left + view.pixelX(point.x()), top + view.pixelY(point.y())};
  };
  DrawnPath drawn;
  auto moveTo = [&](const Eigen::Vector2d& point) {
    const auto [x, y] = pixel(point);
    drawn.segments.push_back({.x = x, .y = y, .move = true});
    drawn.samples.emplace_back(x, y);
  };
  const std::vector<FlownArc> arcs =
      isGeolocation(record) ? flownArcs(robot.poses) : std::vector<FlownArc>{};
  if (arcs.empty()) {
    for (const auto& [x, y] : planarPoints(robot.poses, robot.id, "true")) {
      const auto [pixel_x, pixel_y] = pixel(Eigen::Vector2d(x, y));
      drawn.segments.push_back({.x = pixel_x, .y = pixel_y, .move = drawn.segments.empty()});
      drawn.samples.emplace_back(pixel_x, pixel_y);
    }
    return drawn;
  }
  const FlownArc* previous = nullptr;
  for (const FlownArc& arc : arcs) {
    if (previous == nullptr || previous->end != arc.start) moveTo(arc.start);  // a gap
    previous = &arc;
    const auto [x, y] = pixel(arc.end);
    const double radius = view.pixels(arc.radius());
    const bool curved = std::isfinite(radius) &&
                        radius * (1.0 - std::cos(std::abs(arc.swept) / 2.0)) >= kStraightSagitta;
    drawn.segments.push_back(
        {.x = x,
         .y = y,
         .radius = curved ? radius : std::numeric_limits<double>::infinity(),
         // Screen y points down: a left (counter-clockwise) turn in the world
         // is counter-clockwise on screen too, SVG's sweep flag 0.
         .clockwise = arc.swept<0.0, .large_arc = std::abs(arc.swept)> std::numbers::pi});
    for (int j = 1; j <= kArcSamples; ++j) {
      drawn.samples.push_back(pixel(arc.pointAt(static_cast<double>(j) / kArcSamples)));
    }
  }
  return drawn;
}

// Index of the heading in a pose: (x, y, altitude, heading, roll) or (x, y, heading).
std::size_t headingIndex(const MissionRecord& record) { return isGeolocation(record) ? 3 : 2; }

// Step ticks across every robot's true path, each labelled with its step, every
// pathStepTickInterval() steps; a label that would touch one already placed (where a robot loiters
// or the paths cross) is left out with its tick.
void drawStepTicks(SvgWriter& svg, const MissionRecord& record, const EqualAspectView& view,
                   double left, double top) {
  const int interval = pathStepTickInterval(record.steps);
  const std::size_t heading = headingIndex(record);
  std::vector<std::pair<double, double>> placed;
  svg.openGroup("class=\"step-ticks\" stroke-linejoin=\"round\" paint-order=\"stroke\"" +
                attribute("data-interval", std::to_string(interval)));
  for (std::size_t i = 0; i < record.robots.size(); ++i) {
    const RobotTrack& robot = record.robots[i];
    const std::string& colour = robotPalette()[i % robotPalette().size()];
    const auto every = static_cast<std::size_t>(interval);
    for (std::size_t k = every; k < robot.poses.size(); k += every) {
      const std::vector<double>& pose = robot.poses[k];
      if (pose.size() <= heading || !std::isfinite(pose[0]) || !std::isfinite(pose[1]) ||
          !std::isfinite(pose[heading])) {
        continue;
      }
      const double x = left + view.pixelX(pose[0]), y = top + view.pixelY(pose[1]);
      // The path's direction on screen is (cos h, -sin h); its left normal there (sin h, cos h)
      // points to the robot's right in the world, where the label goes.
      const double normal_x = std::sin(pose[heading]), normal_y = std::cos(pose[heading]);
      const double label_x = x + kStepLabelOffset * normal_x;
      const double label_y = y + kStepLabelOffset * normal_y;
      if (std::any_of(placed.begin(), placed.end(), [&](const auto& other) {
            return std::hypot(other.first - label_x, other.second - label_y) < kStepLabelSpacing;
          })) {
        continue;
      }
      placed.emplace_back(label_x, label_y);
      const std::string data = attribute("data-robot", std::to_string(robot.id.value)) +
                               attribute("data-step", std::to_string(k));
      svg.line(x - kStepTickHalfLength * normal_x, y - kStepTickHalfLength * normal_y,
               x + kStepTickHalfLength * normal_x, y + kStepTickHalfLength * normal_y,
               "class=\"step-tick\" stroke=\"" + colour + "\" stroke-width=\"1.6\"" + data);
      svg.text(label_x, label_y + 3.5, std::to_string(k), 9.5, "middle",
               "class=\"step-label\" fill=\"" + colour +
                   "\" stroke=\"#ffffff\" stroke-width=\"2.5\"" + data);
    }
  }
  svg.closeGroup();
}

std::string renderPathFigure(const MissionRecord& record) {
  const PathFigureView framed = pathFigureView(record);
  const PlotBounds bounds{framed.min_x, framed.min_y, framed.max_x, framed.max_y};
  const EqualAspectView view(bounds, 380.0, 600.0, 300.0, 600.0);
  const PlotBounds& visible = view.visible();
  const bool geolocation = isGeolocation(record);

  // Legend first: its size decides the figure's width.
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < record.robots.size(); ++i) {
    const std::string& colour = robotPalette()[i % robotPalette().size()];
    const RobotTrack& robot = record.robots[i];
    const bool estimated = !robot.estimated_poses.empty();
    LegendEntry entry;
    entry.label = robotName(record, robot.id) + (estimated ? " true path" : " path");
    entry.colour = colour;
    entry.line = true;
    legend.push_back(entry);
    if (estimated) {
      LegendEntry dashed;
      dashed.label = robotName(record, robot.id) + " estimated";
      dashed.colour = colour;
      dashed.line = true;
      dashed.dash = "6 4";
      legend.push_back(dashed);
    }
  }
  if (!record.robots.empty()) {
    LegendEntry start;
    start.label = "start";
    start.colour = "#333333";
    start.marker = true;
    start.shape = MarkerShape::kCircle;
    start.filled = false;
    legend.push_back(start);
  }
  const bool ticks = record.steps >= 2 && !record.robots.empty();
  if (ticks) {
    const int interval = pathStepTickInterval(record.steps);
    LegendEntry tick;
    tick.label = "step ticks every " + std::to_string(interval) + " (0-" +
                 std::to_string(record.steps) + ")";
    tick.colour = "#333333";
    tick.line = true;
    tick.tick = true;
    legend.push_back(tick);
  }
  int detected = 0, with_ellipse = 0;
  for (const TargetTrack& target : record.targets) {
    if (finalEstimate(target)) ++detected;
    if (!target.final_matrix.empty() && horizontalCovariance(target, record.matrix_kind)) {
      ++with_ellipse;
    }
  }
  const std::string thing = geolocation ? "target" : "feature";
  if (!record.targets.empty()) {
    LegendEntry truth;
    truth.label = "true " + thing;
    truth.colour = kTruthColour;
    truth.marker = true;
    truth.shape = MarkerShape::kCross;
    legend.push_back(truth);
  }
  if (detected > 0) {
    LegendEntry estimate;
    estimate.label = "final estimate";
    estimate.colour = kEstimateColour;
    estimate.marker = true;
    estimate.shape = MarkerShape::kDot;
    legend.push_back(estimate);
  }
  if (with_ellipse > 0) {
    LegendEntry ellipse;
    ellipse.label = "95% ellipse (x, y)";
    ellipse.colour = kEstimateColour;
    ellipse.ellipse = true;
    legend.push_back(ellipse);
  }
  if (!record.initial_zones.empty()) {
    LegendEntry zone;
    zone.label = "initial no-go zone";
    zone.colour = kZoneColour;
    zone.circle = true;
    zone.dash = "5 4";
    legend.push_back(zone);
  }
  if (!record.intermediate_zones.empty()) {
    LegendEntry zone;
    zone.label = "zones at steps";
    for (std::size_t i = 0; i < record.intermediate_zones.size(); ++i) {
      zone.label += (i == 0 ? " " : ", ") + std::to_string(record.intermediate_zones[i].step);
    }
    zone.colour = kZoneColour;
    zone.circle = true;
    zone.dash = kIntermediateZoneDash;
    legend.push_back(zone);
  }
  if (!record.final_zones.empty()) {
    LegendEntry zone;
    zone.label = "final no-go zone";
    zone.colour = kZoneColour;
    zone.circle = true;
    legend.push_back(zone);
  }
  if (framed.shows_area) {
    LegendEntry area;
    area.label = "working area";
    area.colour = kAreaColour;
    area.box = true;
    legend.push_back(area);
  }

  const double plot_left = kLeftMargin;
  const double plot_top = kTopMargin;
  const double legend_left = plot_left + view.width() + kLegendGap;
  const double width = legend_left + legendWidth(legend) + kRightMargin;
  // Below the top view, where a 95% ellipse is a few pixels there, each target's at its own
  // scale (geolocation; a SPLAM map's features are too many).
  const std::vector<TargetEllipse> ellipses = targetEllipses(record);
  const bool insets = geolocation && !ellipses.empty() && ellipses.size() <= kMostInsets;
  const int per_row = std::max(1, static_cast<int>((width - plot_left - kRightMargin + kInsetGap) /
                                                   (kInsetSize + kInsetGap)));
  const int inset_rows = insets ? (static_cast<int>(ellipses.size()) + per_row - 1) / per_row : 0;
  const double plot_height = std::max(view.height(), legendHeight(legend));
  const double insets_top = plot_top + plot_height + kBottomMargin + kInsetGap;
  const double height = plot_top + plot_height + kBottomMargin +
                        inset_rows * (kInsetSize + kInsetGap + 6.0) + (insets ? 8.0 : 0.0);
  auto px = [&](double x) { return plot_left + view.pixelX(x); };
  auto py = [&](double y) { return plot_top + view.pixelY(y); };

  const std::string title = record.scenario.empty() ? std::string("mission") : record.scenario;
  const std::string heading = title + ": " + (record.strategy.empty() ? "?" : record.strategy) +
                              ", N = " + std::to_string(record.horizon);
  SvgWriter svg(width, height, "path-figure", "Paths of " + heading);

  svg.text(plot_left, 22.0, truncateText(heading, static_cast<int>((width - plot_left) / 9.6)),
           16.0, "start", "font-weight=\"bold\"");
  std::string subtitle =
      (record.mission.empty() ? std::string("mission") : record.mission) + ", " +
      std::to_string(record.steps) + " steps, " + std::to_string(record.robots.size()) +
      (record.robots.size() == 1 ? " robot, " : " robots, ") +
      std::to_string(record.targets.size()) + " " + thing +
      (record.targets.size() == 1 ? "" : "s") + ", " + std::to_string(record.options) +
      " options, seed " + std::to_string(record.seed);
  svg.text(plot_left, 42.0, truncateText(subtitle, static_cast<int>((width - plot_left) / 7.2)),
           12.0, "start", "fill=\"#444444\"");

  // Grid and ticks: one step for both axes, since they share a scale.
  const double step = niceTickStep(std::max(visible.width(), visible.height()), 7);
  const std::vector<double> x_ticks = linearTicks(visible.min_x, visible.max_x, step);
  const std::vector<double> y_ticks = linearTicks(visible.min_y, visible.max_y, step);
  svg.openGroup("class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"0.8\"");
  for (double tick : x_ticks) svg.line(px(tick), plot_top, px(tick), plot_top + view.height(), "");
  for (double tick : y_ticks) svg.line(plot_left, py(tick), plot_left + view.width(), py(tick), "");
  svg.closeGroup();

  svg.openClippedGroup(plot_left, plot_top, view.width(), view.height());
  if (framed.shows_area) {
    svg.rect(px(record.area_min_x), py(record.area_max_y),
             view.pixels(record.area_max_x - record.area_min_x),
             view.pixels(record.area_max_y - record.area_min_y),
             std::string("class=\"working-area\" fill=\"none\" stroke=\"") + kAreaColour +
                 "\" stroke-width=\"2.5\"");
  }
  for (const ZoneRecord& zone : record.initial_zones) {
    svg.circle(px(zone.centre_x), py(zone.centre_y), view.pixels(zone.radius),
               std::string("class=\"zone-initial\" fill=\"none\" stroke=\"") + kZoneColour +
                   "\" stroke-width=\"1.4\" stroke-dasharray=\"6 4\"" +
                   attribute("data-target", std::to_string(zone.target.value)));
  }
  // The zones as they shrank, between the initial and the final ones: lighter, thin and dotted.
  for (const ZonesAtStep& at_step : record.intermediate_zones) {
    for (const ZoneRecord& zone : at_step.zones) {
      svg.circle(px(zone.centre_x), py(zone.centre_y), view.pixels(zone.radius),
                 std::string("class=\"zone-intermediate\" fill=\"none\" stroke=\"") + kZoneColour +
                     "\" stroke-opacity=\"0.55\" stroke-width=\"1.1\"" + " stroke-dasharray=\"" +
                     kIntermediateZoneDash + "\"" +
                     attribute("data-target", std::to_string(zone.target.value)) +
                     attribute("data-step", std::to_string(at_step.step)));
    }
  }
  for (const ZoneRecord& zone : record.final_zones) {
    svg.circle(px(zone.centre_x), py(zone.centre_y), view.pixels(zone.radius),
               std::string("class=\"zone-final\" fill=\"") + kZoneColour +
                   "\" fill-opacity=\"0.06\" stroke=\"" + kZoneColour + "\" stroke-width=\"1.6\"" +
                   attribute("data-target", std::to_string(zone.target.value)));
  }
  for (const TargetEllipse& item : ellipses) {
    // Keep a hairline ellipse visible; clip absurd ones so the renderer is not asked for 1e12 px.
    const double limit = 50.0 * std::max(view.width(), view.height());
    const UncertaintyEllipse& ellipse = item.ellipse;
    drawTargetEllipse(svg, "uncertainty-ellipse", item, px(ellipse.centre.x()),
                      py(ellipse.centre.y()),
                      std::min(std::max(view.pixels(ellipse.semi_major), 0.5), limit),
                      std::min(std::max(view.pixels(ellipse.semi_minor), 0.5), limit));
  }

  std::vector<PixelPath> true_paths;
  for (std::size_t i = 0; i < record.robots.size(); ++i) {
    const RobotTrack& robot = record.robots[i];
    const std::string& colour = robotPalette()[i % robotPalette().size()];
    PixelPath estimated;
    for (const auto& [x, y] : planarPoints(robot.estimated_poses, robot.id, "estimated")) {
      estimated.emplace_back(px(x), py(y));
    }
    if (!robot.estimated_poses.empty()) {
      svg.path(estimated, "class=\"estimated-path\" fill=\"none\" stroke=\"" + colour +
                              "\" stroke-width=\"1.4\" stroke-dasharray=\"6 4\" "
                              "stroke-opacity=\"0.85\" stroke-linejoin=\"round\"" +
                              attribute("data-robot", std::to_string(robot.id.value)));
    }
    DrawnPath path = drawnTruePath(record, robot, view, plot_left, plot_top);
    svg.arcPath(path.segments,
                "class=\"robot-path\" fill=\"none\" stroke=\"" + colour +
                    "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"" +
                    attribute("data-robot", std::to_string(robot.id.value)));
    true_paths.push_back(std::move(path.samples));
  }
  if (ticks) drawStepTicks(svg, record, view, plot_left, plot_top);
  for (std::size_t i = 0; i < true_paths.size(); ++i) {
    const PixelPath& path = true_paths[i];
    const std::string& colour = robotPalette()[i % robotPalette().size()];
    const double total = pathLength(path);
    // Arrowheads along the path, but never two on top of each other where it loops (a UAV
    // circling a target passes the same place many times), nor one beside the final arrow.
    std::vector<std::pair<double, double>> placed;
    auto crowded = [&](double x, double y) {
      return std::any_of(placed.begin(), placed.end(), [&](const auto& other) {
        return std::hypot(other.first - x, other.second - y) < 28.0;
      });
    };
    const std::optional<double> final_direction = finalDirection(path);
    if (final_direction) placed.push_back(path.back());
    if (total > 30.0) {
      for (const auto& [point, direction] : arrowPlaces(path, std::max(total / 7.0, 60.0))) {
        if (crowded(point.first, point.second)) continue;
        drawArrowhead(svg, point.first, point.second, direction, colour, 11.0);
        placed.push_back(point);
      }
    }
    if (final_direction) {
      drawArrowhead(svg, path.back().first, path.back().second, *final_direction, colour, 12.0);
    }
    if (!path.empty()) {
      svg.circle(
          path.front().first, path.front().second, 5.5,
          "class=\"path-start\" fill=\"#ffffff\" stroke=\"" + colour + "\" stroke-width=\"2\"");
    }
  }

  for (const TargetTrack& target : record.targets) {
    svg.openGroup("class=\"target-truth\"" +
                  attribute("data-target", std::to_string(target.id.value)));
    drawMarker(svg, MarkerShape::kCross, px(target.truth[0]), py(target.truth[1]), 9.0,
               kTruthColour, true);
    svg.closeGroup();
  }
  for (const TargetTrack& target : record.targets) {
    const std::optional<std::vector<double>> estimate = finalEstimate(target);
    if (!estimate || estimate->size() < 2) continue;
    svg.circle(px((*estimate)[0]), py((*estimate)[1]), 3.2,
               std::string("class=\"target-estimate\" fill=\"") + kEstimateColour +
                   "\" stroke=\"#ffffff\" stroke-width=\"0.8\"" +
                   attribute("data-target", std::to_string(target.id.value)));
  }
  if (record.targets.size() <= 40) {
    svg.openGroup(
        "class=\"target-labels\" fill=\"#222222\" stroke=\"#ffffff\" "
        "stroke-width=\"3\" paint-order=\"stroke\" stroke-linejoin=\"round\"");
    for (const TargetTrack& target : record.targets) {
      svg.text(px(target.truth[0]) + 6.0, py(target.truth[1]) - 6.0,
               targetPrefix(record) + std::to_string(target.id.value), 10.5, "start");
    }
    svg.closeGroup();
  }
  svg.closeGroup();  // Clipped plot content.

  // Frame, ticks and labels on top of the content.
  svg.rect(plot_left, plot_top, view.width(), view.height(),
           "fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"");
  svg.openGroup("class=\"ticks\" fill=\"#222222\"");
  const double bottom = plot_top + view.height();
  for (double tick : x_ticks) {
    svg.line(px(tick), bottom, px(tick), bottom + 5.0, "stroke=\"#333333\"");
    svg.text(px(tick), bottom + 18.0, formatTick(tick, step), kTickFont, "middle");
  }
  for (double tick : y_ticks) {
    svg.line(plot_left - 5.0, py(tick), plot_left, py(tick), "stroke=\"#333333\"");
    svg.text(plot_left - 8.0, py(tick) + 4.0, formatTick(tick, step), kTickFont, "end");
  }
  svg.closeGroup();
  svg.text(plot_left + view.width() / 2.0, bottom + 40.0, geolocation ? "x (east) [m]" : "x [m]",
           kLabelFont, "middle");
  svg.verticalText(16.0, plot_top + view.height() / 2.0, geolocation ? "y (north) [m]" : "y [m]",
                   kLabelFont);
  if (record.robots.empty() && record.targets.empty()) {
    svg.text(plot_left + view.width() / 2.0, plot_top + view.height() / 2.0, "no paths recorded",
             14.0, "middle", "fill=\"#777777\"");
  }
  drawLegend(svg, legend, legend_left, plot_top);
  if (insets) {
    for (std::size_t i = 0; i < ellipses.size(); ++i) {
      const int row = static_cast<int>(i) / per_row, column = static_cast<int>(i) % per_row;
      drawEllipseInset(svg, record, ellipses[i], plot_left + column * (kInsetSize + kInsetGap),
                       insets_top + row * (kInsetSize + kInsetGap + 6.0));
    }
  }
  return svg.finish();
}

}  // namespace
}  // namespace igmpc::report

namespace igmpc {

std::string pathFigureSvg(const MissionRecord& record) { return report::renderPathFigure(record); }

}  // namespace igmpc
