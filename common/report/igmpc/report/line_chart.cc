// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/line_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "igmpc/core/error.h"
#include "igmpc/report/axis_ticks.h"
#include "igmpc/report/number_format.h"
#include "igmpc/report/svg_writer.h"
#include "igmpc/report/text_escaping.h"

namespace igmpc {
namespace {

using report::attribute;
using report::estimatedTextWidth;
using report::LegendEntry;
using report::MarkerShape;
using report::SvgWriter;

constexpr double kTickFont = 11.0;
constexpr double kLabelFont = 13.0;
constexpr int kMarkerLimit = 60;
constexpr std::size_t kMaxLegendCharacters = 30;

/// One axis in "transformed" units (log10 of the value on a log axis), with its tick labels.
struct ChartAxis {
  bool log = false;
  double low = 0.0, high = 1.0;  ///< Transformed limits.
  std::vector<double> ticks;     ///< Transformed positions of labelled ticks.
  std::vector<std::string> labels;
  std::vector<double> minor_ticks;  ///< Transformed positions of unlabelled grid lines.

  double transformed(double value) const { return log ? std::log10(value) : value; }
  /// Position in [0, 1] along the axis.
  double fraction(double value) const { return (transformed(value) - low) / (high - low); }
};

ChartAxis fitAxis(AxisScale scale, double low, double high) {
  ChartAxis axis;
  if (scale == AxisScale::kLog) {
    const report::LogAxis fitted = report::LogAxis::fit(low, high);
    axis.log = true;
    axis.low = fitted.low_exponent;
    axis.high = fitted.high_exponent;
    for (int exponent : fitted.tick_exponents) {
      axis.ticks.push_back(exponent);
      axis.labels.push_back(report::powerOfTenLabel(exponent));
    }
    if (fitted.high_exponent - fitted.low_exponent <= 4) {
      for (int exponent = fitted.low_exponent; exponent < fitted.high_exponent; ++exponent) {
        for (int multiple = 2; multiple <= 9; ++multiple) {
          axis.minor_ticks.push_back(exponent + std::log10(static_cast<double>(multiple)));
        }
      }
    }
    return axis;
  }
  const report::LinearAxis fitted = report::LinearAxis::fit(low, high, 6);
  axis.low = fitted.low;
  axis.high = fitted.high;
  axis.ticks = fitted.ticks;
  for (double tick : fitted.ticks) axis.labels.push_back(report::formatTick(tick, fitted.step));
  return axis;
}

void checkPositive(const LineChart& chart, bool y_axis) {
  for (const LineSeries& series : chart.series) {
    for (const auto& [x, y] : series.points) {
      const double value = y_axis ? y : x;
      if (std::isfinite(x) && std::isfinite(y) && value <= 0.0) {
        throw InvalidArgument("lineChartSvg: a log " + std::string(y_axis ? "y" : "x") +
                              " axis needs positive values; series \"" + series.name +
                              "\" has the point (" + report::formatNumber(x) + ", " +
                              report::formatNumber(y) + ")");
      }
    }
  }
}

}  // namespace

AxisScale resolvedScale(AxisScale scale, const std::vector<double>& values) {
  if (scale != AxisScale::kAuto) return scale;
  std::vector<double> finite;
  for (double value : values) {
    if (!std::isfinite(value)) continue;
    if (value <= 0.0) return AxisScale::kLinear;
    finite.push_back(value);
  }
  if (finite.empty()) return AxisScale::kLinear;
  // Judged on the 5th to 95th percentiles (nearest rank), so that one value apart (a mission's
  // step 0, before the first update) does not put the whole curve on a log axis.
  std::sort(finite.begin(), finite.end());
  const auto rank = [&](double q) {
    const auto index = static_cast<std::size_t>(std::ceil(q * finite.size()));
    return finite[std::clamp<std::size_t>(index, 1, finite.size()) - 1];
  };
  return rank(0.95) > 100.0 * rank(0.05) ? AxisScale::kLog : AxisScale::kLinear;
}

std::string lineChartSvg(const LineChart& chart) {
  if (chart.width < 240.0 || chart.height < 180.0) {
    throw InvalidArgument("lineChartSvg: the chart must be at least 240 x 180 px, got " +
                          report::formatNumber(chart.width) + " x " +
                          report::formatNumber(chart.height));
  }
  std::vector<double> xs, ys;
  for (const LineSeries& series : chart.series) {
    if (!series.errors.empty() && series.errors.size() != series.points.size()) {
      throw InvalidArgument("lineChartSvg: series \"" + series.name + "\" has " +
                            std::to_string(series.errors.size()) + " error bars for " +
                            std::to_string(series.points.size()) + " points");
    }
    for (std::size_t p = 0; p < series.points.size(); ++p) {
      const auto [x, y] = series.points[p];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      xs.push_back(x);
      ys.push_back(y);
      const double error = series.errors.empty() ? 0.0 : std::abs(series.errors[p]);
      if (std::isfinite(error) && error > 0.0) {
        ys.push_back(y + error);
        // On a log axis a bar that would reach zero or below is drawn down to the axis.
        if (chart.y_scale != AxisScale::kLog || y - error > 0.0) ys.push_back(y - error);
      }
    }
  }
  const bool empty = xs.empty();
  if (chart.reference_y && std::isfinite(*chart.reference_y)) ys.push_back(*chart.reference_y);
  const AxisScale x_scale = resolvedScale(chart.x_scale, xs);
  const AxisScale y_scale = resolvedScale(chart.y_scale, ys);
  if (x_scale == AxisScale::kLog) checkPositive(chart, false);
  if (y_scale == AxisScale::kLog) checkPositive(chart, true);
  if (y_scale == AxisScale::kLog && chart.reference_y && !(*chart.reference_y > 0.0)) {
    throw InvalidArgument("lineChartSvg: the reference line of a log y axis must be positive");
  }
  auto range = [](const std::vector<double>& values, AxisScale scale) {
    if (values.empty())
      return std::pair<double, double>(scale == AxisScale::kLog ? 1.0 : 0.0,
                                       scale == AxisScale::kLog ? 10.0 : 1.0);
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    return std::pair<double, double>(*low, *high);
  };
  const auto [x_low, x_high] = range(xs, x_scale);
  const auto [y_low, y_high] = range(ys, y_scale);
  const ChartAxis x_axis = fitAxis(x_scale, x_low, x_high);
  // A little room above and below the data, so a curve or the reference line does not run
  // along the frame (but no negative axis for non-negative data).
  const double y_margin = y_scale == AxisScale::kLog ? 0.0 : 0.04 * (y_high - y_low);
  const ChartAxis y_axis =
      fitAxis(y_scale, y_low >= 0.0 ? std::max(0.0, y_low - y_margin) : y_low - y_margin,
              y_high + y_margin);

  // Legend entries: one per series (colour + marker shape), then the reference line.
  const std::vector<std::string>& palette = report::seriesPalette();
  const MarkerShape shapes[] = {MarkerShape::kCircle, MarkerShape::kSquare, MarkerShape::kTriangle,
                                MarkerShape::kDiamond};
  // Series i: shape i mod 4 and dash (i / 4) mod 4, so 16 series differ without colour.
  const char* const dashes[] = {"", "8 4", "2 3", "8 3 2 3"};
  auto dashOf = [&](std::size_t i) { return std::string(dashes[(i / 4) % 4]); };
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    LegendEntry entry;
    entry.label =
        chart.series[i].name.empty() ? "series " + std::to_string(i + 1) : chart.series[i].name;
    entry.colour = palette[i % palette.size()];
    entry.line = chart.series[i].line;
    entry.dash = dashOf(i);
    entry.marker = (chart.series[i].markers || !chart.series[i].line) &&
                   chart.series[i].points.size() <= static_cast<std::size_t>(kMarkerLimit);
    entry.shape = shapes[i % 4];
    legend.push_back(entry);
  }
  if (chart.reference_y) {
    LegendEntry entry;
    entry.label = chart.reference_label.empty() ? "y = " + report::formatNumber(*chart.reference_y)
                                                : chart.reference_label;
    entry.colour = "#555555";
    entry.line = true;
    entry.dash = "6 4";
    legend.push_back(entry);
  }
  if (legend.size() == 1 && chart.series.size() == 1 && !chart.reference_y) legend.clear();

  double widest_y_label = 0.0;
  for (const std::string& label : y_axis.labels) {
    widest_y_label = std::max(widest_y_label, estimatedTextWidth(label, kTickFont));
  }
  const double plot_left = 34.0 + widest_y_label;
  const double plot_top = chart.title.empty() ? 16.0 : 40.0;
  const double legend_width = report::legendWidth(legend, kMaxLegendCharacters);
  const double plot_right = chart.width - 14.0 - (legend.empty() ? 0.0 : legend_width + 14.0);
  const double plot_bottom = chart.height - 48.0;
  if (plot_right - plot_left < 120.0 || plot_bottom - plot_top < 100.0) {
    throw InvalidArgument("lineChartSvg: " + report::formatNumber(chart.width) + " x " +
                          report::formatNumber(chart.height) +
                          " px leaves no room for the plot next to the legend; make it larger");
  }
  auto px = [&](double x) { return plot_left + x_axis.fraction(x) * (plot_right - plot_left); };
  auto py = [&](double y) { return plot_bottom - y_axis.fraction(y) * (plot_bottom - plot_top); };
  auto tx = [&](double t) {  // From transformed units.
    return plot_left + (t - x_axis.low) / (x_axis.high - x_axis.low) * (plot_right - plot_left);
  };
  auto ty = [&](double t) {
    return plot_bottom - (t - y_axis.low) / (y_axis.high - y_axis.low) * (plot_bottom - plot_top);
  };

  SvgWriter svg(chart.width, chart.height, "line-chart",
                chart.title.empty() ? chart.y_label + " against " + chart.x_label : chart.title);
  if (!chart.title.empty()) {
    svg.text(plot_left, 24.0,
             report::truncateText(chart.title, static_cast<int>((chart.width - plot_left) / 9.6)),
             15.0, "start", "font-weight=\"bold\"");
  }
  svg.openGroup("class=\"grid\" stroke-width=\"0.8\"");
  for (double t : x_axis.minor_ticks)
    svg.line(tx(t), plot_top, tx(t), plot_bottom, "stroke=\"#f0f0f0\"");
  for (double t : y_axis.minor_ticks)
    svg.line(plot_left, ty(t), plot_right, ty(t), "stroke=\"#f0f0f0\"");
  for (double t : x_axis.ticks) svg.line(tx(t), plot_top, tx(t), plot_bottom, "stroke=\"#dddddd\"");
  for (double t : y_axis.ticks) svg.line(plot_left, ty(t), plot_right, ty(t), "stroke=\"#dddddd\"");
  svg.closeGroup();

  if (chart.reference_y && std::isfinite(*chart.reference_y)) {
    svg.line(plot_left, py(*chart.reference_y), plot_right, py(*chart.reference_y),
             "class=\"reference-line\" stroke=\"#555555\" stroke-width=\"1.4\" "
             "stroke-dasharray=\"6 4\"");
  }
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const LineSeries& series = chart.series[i];
    const std::string& colour = palette[i % palette.size()];
    std::vector<std::vector<std::pair<double, double>>> pieces(1);
    for (const auto& [x, y] : series.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) {
        if (!pieces.back().empty()) pieces.emplace_back();
        continue;
      }
      pieces.back().emplace_back(px(x), py(y));
    }
    svg.openGroup("class=\"series\"" + attribute("data-name", series.name));
    if (series.line) {
      const std::string dash = dashOf(i);
      svg.multiPath(pieces, "class=\"series-line\" fill=\"none\" stroke=\"" + colour +
                                "\" stroke-width=\"2\" stroke-linejoin=\"round\"" +
                                (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\""));
    }
    for (std::size_t p = 0; p < series.errors.size(); ++p) {
      const auto [x, y] = series.points[p];
      const double error = std::abs(series.errors[p]);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(error) || error == 0.0) {
        continue;
      }
      const double top = py(y + error);
      const double bottom =
          y - error > 0.0 || y_scale != AxisScale::kLog ? py(y - error) : plot_bottom;
      const double cx = px(x);
      svg.multiPath(
          {{{cx, top}, {cx, bottom}},
           {{cx - 4.0, top}, {cx + 4.0, top}},
           {{cx - 4.0, bottom}, {cx + 4.0, bottom}}},
          "class=\"error-bar\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.4\"");
    }
    if ((series.markers || !series.line) &&
        series.points.size() <= static_cast<std::size_t>(kMarkerLimit)) {
      for (const auto& piece : pieces) {
        for (const auto& [x, y] : piece) {
          report::drawMarker(svg, shapes[i % 4], x, y, 7.0, colour, true);
        }
      }
    }
    svg.closeGroup();
  }
  if (empty) {
    svg.text((plot_left + plot_right) / 2.0, (plot_top + plot_bottom) / 2.0, "no data", 14.0,
             "middle", "fill=\"#777777\"");
  }

  svg.rect(plot_left, plot_top, plot_right - plot_left, plot_bottom - plot_top,
           "fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"");
  svg.openGroup("class=\"ticks\" fill=\"#222222\"");
  for (std::size_t i = 0; i < x_axis.ticks.size(); ++i) {
    const double x = tx(x_axis.ticks[i]);
    svg.line(x, plot_bottom, x, plot_bottom + 5.0, "stroke=\"#333333\"");
    svg.text(x, plot_bottom + 18.0, x_axis.labels[i], kTickFont, "middle");
  }
  for (std::size_t i = 0; i < y_axis.ticks.size(); ++i) {
    const double y = ty(y_axis.ticks[i]);
    svg.line(plot_left - 5.0, y, plot_left, y, "stroke=\"#333333\"");
    svg.text(plot_left - 8.0, y + 4.0, y_axis.labels[i], kTickFont, "end");
  }
  svg.closeGroup();
  const double max_label = (plot_right - plot_left) / (0.6 * kLabelFont);
  svg.text((plot_left + plot_right) / 2.0, plot_bottom + 40.0,
           report::truncateText(chart.x_label, static_cast<int>(max_label)), kLabelFont, "middle");
  svg.verticalText(15.0, (plot_top + plot_bottom) / 2.0,
                   report::truncateText(chart.y_label, static_cast<int>((plot_bottom - plot_top) /
                                                                        (0.6 * kLabelFont))),
                   kLabelFont);
  report::drawLegend(svg, legend, plot_right + 14.0, plot_top, kMaxLegendCharacters);
  return svg.finish();
}

}  // namespace igmpc
