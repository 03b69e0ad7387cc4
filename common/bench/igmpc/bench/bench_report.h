// SPDX-License-Identifier: Apache-2.0
#pragma once

// The files of one `igmpc bench` run: CSV, Markdown, SVG figures and report.html, from the
// tables and targets of bench_summary.h.

#include <string>

#include "igmpc/bench/bench_run.h"

namespace igmpc::bench {

/// Writes DIR/bench.csv (one row per workload and planner), DIR/plans.csv (one row per planning
/// call), DIR/deadlines.csv (one row per planning call under a deadline), DIR/bench.md, the SVG
/// figures and DIR/report.html; returns the Markdown text.
std::string writeBenchReport(const BenchRun& run, const std::string& directory);

}  // namespace igmpc::bench
