// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "igmpc/mission/mission_record.h"
#include "igmpc/report/line_chart.h"

namespace igmpc {

/// The objective value after the update of each step 0..T (MissionRecord::objective_values),
/// y axis labelled with the objective's name. `y_scale` kAuto switches to log10 when the values
/// are positive and span more than two decades (information grows by orders of magnitude).
/// When an objective schedule changes the objective mid-mission, each phase is its own series,
/// named for its objective. Throws InvalidArgument if objective_names and objective_values are
/// both non-empty but of different lengths.
std::string objectiveFigureSvg(const MissionRecord& record, AxisScale y_scale = AxisScale::kAuto);

/// An objective's name as run.json writes it ("min_eig(information)") in words with its unit,
/// for an axis: "min eigenvalue of information [1/m^2]", "trace(P) per row [m^2]"; a name it
/// does not know is returned as it is.
std::string objectiveAxisLabel(const std::string& name);

/// The chart objectiveFigureSvg() draws, for callers that want to restyle it.
LineChart objectiveChart(const MissionRecord& record, AxisScale y_scale = AxisScale::kAuto);

}  // namespace igmpc
