// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/axis_ticks.h"

#include <algorithm>
#include <cmath>

#include "igmpc/core/error.h"

namespace igmpc::report {

double niceTickStep(double range, int target_count) {
  if (!(range > 0.0) || !std::isfinite(range) || target_count < 1) {
    throw InvalidArgument("niceTickStep: expected a finite range > 0 and target_count >= 1");
  }
  const double raw = range / target_count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  double nice = 10.0;
  if (fraction <= 1.0 + 1e-9) {
    nice = 1.0;
  } else if (fraction <= 2.0 + 1e-9) {
    nice = 2.0;
  } else if (fraction <= 5.0 + 1e-9) {
    nice = 5.0;
  }
  return nice * power;
}

std::vector<double> linearTicks(double low, double high, double step) {
  std::vector<double> ticks;
  if (!(step > 0.0) || !std::isfinite(low) || !std::isfinite(high) || low > high) return ticks;
  const double tolerance = 1e-9 * step;
  const double first = std::ceil((low - tolerance) / step);
  const double last = std::floor((high + tolerance) / step);
  if (last - first > 10000) return ticks;  // A step far too small for the range: no ticks.
  for (double index = first; index <= last; index += 1.0) {
    const double tick = index * step;
    ticks.push_back(std::abs(tick) < tolerance ? 0.0 : tick);
  }
  return ticks;
}

LinearAxis LinearAxis::fit(double data_low, double data_high, int target_count) {
  if (!std::isfinite(data_low) || !std::isfinite(data_high) || data_low > data_high) {
    throw InvalidArgument("LinearAxis::fit: expected finite data_low <= data_high");
  }
  if (data_high - data_low <= 1e-12 * std::max(std::abs(data_low), std::abs(data_high))) {
    const double half = data_low == 0.0 ? 1.0 : 0.1 * std::abs(data_low);
    data_low -= half;
    data_high += half;
  }
  LinearAxis axis;
  axis.step = niceTickStep(data_high - data_low, target_count);
  axis.low = std::floor(data_low / axis.step + 1e-9) * axis.step;
  axis.high = std::ceil(data_high / axis.step - 1e-9) * axis.step;
  axis.ticks = linearTicks(axis.low, axis.high, axis.step);
  return axis;
}

LogAxis LogAxis::fit(double data_low, double data_high) {
  if (!(data_low > 0.0) || !std::isfinite(data_low) || !std::isfinite(data_high) ||
      data_low > data_high) {
    throw InvalidArgument("LogAxis::fit: expected finite 0 < data_low <= data_high");
  }
  LogAxis axis;
  axis.low_exponent = static_cast<int>(std::floor(std::log10(data_low) + 1e-9));
  axis.high_exponent = static_cast<int>(std::ceil(std::log10(data_high) - 1e-9));
  if (axis.high_exponent <= axis.low_exponent) axis.high_exponent = axis.low_exponent + 1;
  const int decades = axis.high_exponent - axis.low_exponent;
  const int every = std::max(1, (decades + 7) / 8);
  for (int exponent = axis.low_exponent; exponent <= axis.high_exponent; ++exponent) {
    if ((exponent - axis.low_exponent) % every == 0) axis.tick_exponents.push_back(exponent);
  }
  return axis;
}

}  // namespace igmpc::report
