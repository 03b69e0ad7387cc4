// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <CLI/CLI.hpp>

#include "igmpc/report/report_content.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc::cli {

/// Adds `igmpc run SCENARIO [flags]`: loads a scenario file, applies the flags over it, runs the
/// mission in this process with a progress line on stderr, writes DIR/run.json and prints a short
/// summary on stdout. A bad scenario or flag ends with its one-line error on stderr and exit
/// code 2.
void addRunCommand(CLI::App& app);

/// The scenario's key parameters for a report's "Parameters" table (`igmpc run`, and `igmpc
/// report` from a record's provenance).
ReportParameters scenarioParameters(const Scenario& scenario);

}  // namespace igmpc::cli
