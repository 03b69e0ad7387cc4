#pragma once

#include <CLI/CLI.hpp>

namespace igmpc::cli {

/// Adds `igmpc run SCENARIO [flags]`: loads a scenario file, applies the flags over it, runs the
/// mission in this process with a progress line on stderr, writes DIR/run.json and prints a short
/// summary on stdout. A bad scenario or flag ends with its one-line error on stderr and exit
/// code 2.
void addRunCommand(CLI::App& app);

}  // namespace igmpc::cli
