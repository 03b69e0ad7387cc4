// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

namespace igmpc::report {

/// A "nice" distance between ticks (1, 2 or 5 times a power of ten) giving about
/// `target_count` intervals over `range`. Throws InvalidArgument unless range > 0 and
/// target_count >= 1.
double niceTickStep(double range, int target_count);

/// The multiples of `step` inside [low, high] (inclusive, with a tolerance of 1e-9 step), with
/// exact zeros where zero is a tick.
std::vector<double> linearTicks(double low, double high, double step);

/// Axis limits and ticks for data in [low, high] on a linear axis: the data range rounded out to
/// whole ticks. A zero-width range is widened around its value first.
struct LinearAxis {
  double low = 0.0;
  double high = 1.0;
  double step = 0.2;
  std::vector<double> ticks;

  static LinearAxis fit(double data_low, double data_high, int target_count = 6);
};

/// Axis limits and ticks for positive data in [low, high] on a log10 axis: limits at whole
/// decades, a tick every decade, or every few decades so that at most 8 are labelled. Throws
/// InvalidArgument unless 0 < low <= high are finite.
struct LogAxis {
  int low_exponent = 0;
  int high_exponent = 1;
  std::vector<int> tick_exponents;

  static LogAxis fit(double data_low, double data_high);
};

}  // namespace igmpc::report
