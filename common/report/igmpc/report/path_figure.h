// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "igmpc/mission/mission_record.h"

namespace igmpc::report {

/// Margins used to frame the top view; exposed so tests can check what is inside the view.
struct PathFigureLayout {
  double margin_fraction = 0.06;  ///< Margin around the content, fraction of its larger side.
  double minimum_margin = 1.0;    ///< [m]
  /// The working area is drawn (and framed) only if neither side exceeds this multiple of the
  /// larger side of the paths and targets; a far larger area would shrink them to a dot.
  double area_size_factor = 3.0;
  /// A no-go zone frames the view only if its diameter is at most this multiple of the larger
  /// side of the paths and targets (an almost unobserved target has a huge zone).
  double zone_size_factor = 4.0;
};

/// The world box [m] the top view of `record` shows: every robot's true and estimated path, each
/// target's truth and final estimate, the no-go zones (initial, intermediate and final) and, if it
/// is finite and not much larger than the rest, the working area, with a margin. Widened along one
/// axis when the plot keeps its aspect ratio.
struct PathFigureView {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  bool shows_area = false;
};
PathFigureView pathFigureView(const MissionRecord& record, const PathFigureLayout& layout = {});

/// Steps between two step ticks on the paths of a mission of `steps` steps: the smallest 1, 2 or
/// 5 x 10^n that gives at most 8 ticks.
int pathStepTickInterval(int steps);

}  // namespace igmpc::report

namespace igmpc {

/// The top view of a mission as the paper's Figures 1 and 3: each robot's true path in its own
/// colour (start circled, arrowheads along the direction of travel, a tick labelled with the step
/// every pathStepTickInterval() steps; a geolocation UAV's steps drawn as the arcs it flew,
/// FlownArc), SPLAM's estimated path
/// dashed beside it, true target or feature positions (x), final estimates (dot) with the 95%
/// ellipse of their horizontal marginal (geolocation: the top-left 2 x 2 block of the inverse of
/// the 3 x 3 information), the initial (dashed), intermediate (lighter, dotted: run.json's
/// `intermediate_zones`, when it has them) and final (solid) no-go zones and the working
/// area. Equal aspect ratio, ticks in metres, legend and a title naming scenario, strategy and N.
/// SVG elements carry classes for tools and tests: one "robot-path" per robot, "step-tick" and
/// "step-label" (with data-robot and data-step), one
/// "estimated-path" per robot with estimated poses, one "uncertainty-ellipse" per target with a
/// positive-definite final matrix. Throws InvalidArgument on malformed poses, truths or matrices.
std::string pathFigureSvg(const MissionRecord& record);

}  // namespace igmpc
