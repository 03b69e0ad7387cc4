// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "igmpc/mission/mission_record.h"
#include "igmpc/report/report_content.h"

namespace igmpc {

/// One self-contained HTML page for a mission (inline SVG and CSS, nothing fetched, no script):
/// the title, a summary table (scenario, mission, strategy, horizon N, options Nw, seed, steps,
/// final objective, constraint violations, horizon doublings, refinements tried and accepted,
/// timeouts, infeasible steps, mean and max planning time), the top view (pathFigureSvg), the
/// objective over steps (objectiveFigureSvg), a per-target table (id, truth, final estimate,
/// error, final standard deviations), a per-robot table, then the caller's parameters, tables,
/// figures and notes. Deterministic: the same record gives the same bytes.
std::string runReportHtml(const MissionRecord& record, const ReportExtras& extras = {});

/// The per-target table of runReportHtml(): id, truth, final estimate, error (Euclidean, over the
/// truth's coordinates; also horizontal for 3D), and final standard deviations per axis.
ReportTable targetTable(const MissionRecord& record);

/// The summary table of runReportHtml() as (name, value) rows.
ReportParameters summaryRows(const MissionRecord& record);

}  // namespace igmpc
