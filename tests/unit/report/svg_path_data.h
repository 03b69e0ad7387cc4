// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

namespace igmpc::report::testing {

/// One command of an SVG path's `d` attribute: its letter ('M', 'L', 'A', ...) and its numbers
/// (an 'A' holds rx, ry, rotation, large-arc flag, sweep flag, x, y).
struct PathCommand {
  char command = 0;
  std::vector<double> numbers;
};

/// The commands of `d` as SvgWriter writes it (a letter, then numbers separated by spaces).
std::vector<PathCommand> pathCommands(const std::string& d);

}  // namespace igmpc::report::testing
