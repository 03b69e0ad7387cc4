// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace igmpc {

/// How a chart axis maps values to pixels.
enum class AxisScale {
  kLinear,
  kLog,   ///< log10; every value must be positive.
  kAuto,  ///< log10 if all values are positive and their 5th-95th percentiles span more than two
          ///< decades, else linear.
};

/// One named curve of a LineChart.
struct LineSeries {
  std::string name{};
  std::vector<std::pair<double, double>> points{};  ///< (x, y); non-finite points break the line.
  bool markers = true;  ///< Draw a marker at each point (off by itself above 60 points).
  /// Per point, the half-length of its vertical error bar (y - e to y + e), in y units; empty:
  /// no error bars, else one per point (a non-finite or zero one draws no bar).
  std::vector<double> errors{};
  bool line = true;  ///< Join the points; false: markers alone (reference values, for example).
};

/// A small generic chart: several named series, axis labels, a legend and an optional
/// horizontal reference line (e.g. Ratio = 1 in Table 2's "Ratio against N").
struct LineChart {
  std::string title{};
  std::string x_label{};  ///< With units, e.g. "horizon N" or "time [s]".
  std::string y_label{};
  std::vector<LineSeries> series{};
  AxisScale x_scale = AxisScale::kLinear;
  AxisScale y_scale = AxisScale::kLinear;
  std::optional<double> reference_y{};  ///< Dashed horizontal line at this y.
  std::string reference_label{};        ///< Its legend entry, e.g. "Ratio = 1".
  double width = 640.0;                 ///< [px], whole figure.
  double height = 400.0;                ///< [px], whole figure.
};

/// The chart as standalone SVG (also valid inline in HTML). Each series is a group of class
/// "series" holding one "series-line" path (unless `line` is off) and one "error-bar" path per
/// error bar; the reference line has class "reference-line". Series differ in colour, marker
/// shape (four) and, from the fifth on, dash pattern, so that up to 16 stay apart in black and
/// white.
/// A chart without finite points says "no data". Throws InvalidArgument if a series has a
/// non-positive value on a kLog axis or the size is below 240 x 180 px.
std::string lineChartSvg(const LineChart& chart);

/// The scale kAuto resolves to for `values` (kLinear and kLog are returned unchanged): kLog when
/// every finite value is positive and the 95th percentile is more than 100 times the 5th.
AxisScale resolvedScale(AxisScale scale, const std::vector<double>& values);

}  // namespace igmpc
