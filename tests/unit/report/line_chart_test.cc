// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/line_chart.h"

#include <gtest/gtest.h>

#include <cmath>

#include "igmpc/core/error.h"
#include "igmpc/report/objective_figure.h"
#include "test_records.h"
#include "xml_checker.h"

namespace igmpc {
namespace {

using report::testing::countOccurrences;

LineChart ratioChart() {
  LineChart chart;
  chart.title = "Ratio of MPC to greedy information against N";
  chart.x_label = "horizon N";
  chart.y_label = "Ratio";
  chart.series = {{"50 steps", {{1, 1.0}, {2, 2.1}, {3, 3.0}, {5, 4.26}}, true},
                  {"500 steps", {{1, 1.0}, {2, 1.1}, {3, 1.2}, {5, 1.3}}, true}};
  chart.reference_y = 1.0;
  chart.reference_label = "Ratio = 1";
  return chart;
}

TEST(LineChart, DrawsEverySeriesTheReferenceLineAndALegend) {
  const std::string svg = lineChartSvg(ratioChart());
  EXPECT_EQ(report::testing::xmlWellFormednessError(svg), "");
  EXPECT_EQ(countOccurrences(svg, "class=\"series\""), 2);
  EXPECT_EQ(countOccurrences(svg, "class=\"series-line\""), 2);
  EXPECT_EQ(countOccurrences(svg, "class=\"reference-line\""), 1);
  EXPECT_NE(svg.find(">Ratio = 1<"), std::string::npos);
  EXPECT_NE(svg.find(">50 steps<"), std::string::npos);
  EXPECT_NE(svg.find(">horizon N<"), std::string::npos);
  EXPECT_EQ(countOccurrences(svg, "\u00B9"), 0);  // Linear: no powers of ten.
}

TEST(LineChart, LogAxisIsChosenWhenValuesSpanMoreThanTwoDecades) {
  LineChart chart;
  chart.x_label = "targets m";
  chart.y_label = "time [s]";
  chart.y_scale = AxisScale::kAuto;
  chart.series = {{"EETS", {{1, 1e-4}, {2, 1e-3}, {3, 2e-2}, {4, 0.5}}, true}};
  EXPECT_EQ(resolvedScale(AxisScale::kAuto, {1e-4, 0.5}), AxisScale::kLog);
  EXPECT_EQ(resolvedScale(AxisScale::kAuto, {1.0, 50.0}), AxisScale::kLinear);
  EXPECT_EQ(resolvedScale(AxisScale::kAuto, {0.0, 1e6}), AxisScale::kLinear);
  // One value apart (a SPLAM mission's step 0, before the first update) does not make it log.
  std::vector<double> splam(100, 0.05);
  for (std::size_t k = 0; k < splam.size(); ++k) splam[k] += 0.001 * k;
  splam[0] = 9e-5;
  EXPECT_EQ(resolvedScale(AxisScale::kAuto, splam), AxisScale::kLinear);
  splam.assign(100, 1e-4);
  splam.back() = 1.0;
  for (std::size_t k = 50; k < splam.size(); ++k) splam[k] = 1.0;  // half the curve 4 decades up
  EXPECT_EQ(resolvedScale(AxisScale::kAuto, splam), AxisScale::kLog);
  const std::string svg = lineChartSvg(chart);
  EXPECT_EQ(report::testing::xmlWellFormednessError(svg), "");
  EXPECT_NE(svg.find(">10\u207B\u2074<"), std::string::npos);  // 10^-4 labelled.
  EXPECT_NE(svg.find(">10\u2070<"), std::string::npos);        // ... up to 10^0.
}

TEST(LineChart, LogAxisRejectsNonPositiveValues) {
  LineChart chart = ratioChart();
  chart.y_scale = AxisScale::kLog;
  chart.series[0].points.push_back({6, 0.0});
  EXPECT_THROW(lineChartSvg(chart), InvalidArgument);
  chart = ratioChart();
  chart.width = 100.0;
  EXPECT_THROW(lineChartSvg(chart), InvalidArgument);
}

TEST(LineChart, MissingPointsBreakTheLineInsteadOfJoiningAcrossTheGap) {
  LineChart chart;
  chart.series = {{"a", {{0, 1}, {1, 2}, {2, std::nan("")}, {3, 3}, {4, 4}}, false}};
  const std::string svg = lineChartSvg(chart);
  const std::vector<std::string> lines =
      report::testing::startTags(svg, "path", {"class=\"series-line\""});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(countOccurrences(lines[0], "M"), 2);
}

TEST(LineChart, ErrorBarsSpanTheirPointsAndGrowTheAxis) {
  LineChart chart = ratioChart();
  chart.series[0].errors = {0.0, 0.3, 0.4, 2.0};  // the first point (greedy) has none
  const std::string svg = lineChartSvg(chart);
  EXPECT_EQ(report::testing::xmlWellFormednessError(svg), "");
  EXPECT_EQ(countOccurrences(svg, "class=\"error-bar\""), 3);
  // 4.26 + 2.0 is on the axis: without the bar the y ticks would stop at 4.5.
  EXPECT_NE(svg.find(">6<"), std::string::npos);
  chart.series[0].errors = {0.1};  // one for four points
  EXPECT_THROW(lineChartSvg(chart), InvalidArgument);
}

TEST(LineChart, AMarkersOnlySeriesDrawsNoLineAndKeepsItsLegendMarker) {
  LineChart chart = ratioChart();
  chart.series.push_back({"paper", {{2, 1.88}, {5, 4.26}}, true, {}, false});
  const std::string svg = lineChartSvg(chart);
  EXPECT_EQ(countOccurrences(svg, "class=\"series\""), 3);
  EXPECT_EQ(countOccurrences(svg, "class=\"series-line\""), 2);
  EXPECT_NE(svg.find(">paper<"), std::string::npos);
}

TEST(LineChart, FromTheFifthSeriesOnLinesAreDashedSoSixteenDifferInBlackAndWhite) {
  LineChart chart;
  for (int i = 0; i < 8; ++i) {
    chart.series.push_back({"s" + std::to_string(i), {{0, i}, {1, i + 1.0}}, true});
  }
  const std::string svg = lineChartSvg(chart);
  const std::vector<std::string> lines =
      report::testing::startTags(svg, "path", {"class=\"series-line\""});
  ASSERT_EQ(lines.size(), 8u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(lines[i].find("stroke-dasharray"), std::string::npos);
  for (int i = 4; i < 8; ++i)
    EXPECT_NE(lines[i].find("stroke-dasharray=\"8 4\""), std::string::npos);
}

TEST(LineChart, EmptyChartSaysNoData) {
  const std::string svg = lineChartSvg(LineChart{});
  EXPECT_EQ(report::testing::xmlWellFormednessError(svg), "");
  EXPECT_NE(svg.find(">no data<"), std::string::npos);
}

TEST(LineChart, SeriesNamesAreEscaped) {
  LineChart chart = ratioChart();
  chart.series[0].name = "N<5 & \"fast\"";
  const std::string svg = lineChartSvg(chart);
  EXPECT_EQ(svg.find("N<5"), std::string::npos);
  EXPECT_NE(svg.find("N&lt;5 &amp; &quot;fast&quot;"), std::string::npos);
  EXPECT_EQ(report::testing::xmlWellFormednessError(svg), "");
}

TEST(ObjectiveFigure, LabelsTheYAxisWithTheObjectiveAndUsesLogForGrowingInformation) {
  const MissionRecord record = report::testing::geolocationRecord();  // 0.0025 * 1.15^k.
  const LineChart chart = objectiveChart(record);
  EXPECT_EQ(chart.y_label, "min_eigenvalue(information)");
  ASSERT_EQ(chart.series.size(), 1u);
  EXPECT_EQ(chart.series[0].points.size(), record.objective_values.size());
  const std::string svg = objectiveFigureSvg(record);
  EXPECT_EQ(report::testing::xmlWellFormednessError(svg), "");
  EXPECT_NE(svg.find(">min_eigenvalue(information)<"), std::string::npos);
  EXPECT_NE(svg.find(">10\u207B\u00B3<"), std::string::npos);  // Log axis from 10^-3.
  const std::string linear = objectiveFigureSvg(record, AxisScale::kLinear);
  EXPECT_EQ(linear.find(">10\u207B\u00B3<"), std::string::npos);
}

TEST(ObjectiveFigure, TheAxisNamesTheObjectiveInWordsWithItsUnit) {
  EXPECT_EQ(objectiveAxisLabel("min_eig(information)"), "min eigenvalue of information [1/m^2]");
  EXPECT_EQ(objectiveAxisLabel("trace_per_row(covariance)"), "trace(P) per row [m^2]");
  EXPECT_EQ(objectiveAxisLabel("max_eig(covariance)"), "max eigenvalue of covariance [m^2]");
  EXPECT_EQ(objectiveAxisLabel("log_det(information)"), "log det(I)");
  EXPECT_EQ(objectiveAxisLabel("something else"), "something else");
  MissionRecord record = report::testing::geolocationRecord();
  for (std::string& name : record.objective_names) name = "min_eig(information)";
  const std::string svg = objectiveFigureSvg(record);
  EXPECT_NE(svg.find(">min eigenvalue of information [1/m^2]<"), std::string::npos);
}

TEST(ObjectiveFigure, ScheduleChangesGiveOneSeriesPerObjective) {
  MissionRecord record = report::testing::splamRecord();
  for (std::size_t k = 100; k < record.objective_names.size(); ++k) {
    record.objective_names[k] = "max_eigenvalue(covariance)";
  }
  for (std::size_t k = 150; k < record.objective_names.size(); ++k) {
    record.objective_names[k] = record.final_objective_name;
  }
  const LineChart chart = objectiveChart(record);
  ASSERT_EQ(chart.series.size(), 2u);
  EXPECT_EQ(chart.series[0].name, "trace_per_row(covariance)");
  EXPECT_EQ(chart.y_label, "objective value");
  const std::string svg = lineChartSvg(chart);
  EXPECT_EQ(countOccurrences(svg, "class=\"series-line\""), 2);
  record.objective_names.pop_back();
  EXPECT_THROW(objectiveChart(record), InvalidArgument);
}

}  // namespace
}  // namespace igmpc
