// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/objective_figure.h"

#include <algorithm>
#include <cmath>

#include "igmpc/core/error.h"

namespace igmpc {

std::string objectiveAxisLabel(const std::string& name) {
  const std::size_t open = name.find('(');
  if (open == std::string::npos || name.back() != ')') return name;
  const std::string measure = name.substr(0, open);
  const std::string kind = name.substr(open + 1, name.size() - open - 2);
  const bool information = kind == "information";
  if (!information && kind != "covariance") return name;
  const std::string matrix = information ? "I" : "P";
  const std::string unit = information ? " [1/m^2]" : " [m^2]";
  if (measure == "min_eig") return "min eigenvalue of " + kind + unit;
  if (measure == "max_eig") return "max eigenvalue of " + kind + unit;
  if (measure == "trace") return "trace(" + matrix + ")" + unit;
  if (measure == "trace_per_row") return "trace(" + matrix + ") per row" + unit;
  if (measure == "log_det") return "log det(" + matrix + ")";
  return name;
}

LineChart objectiveChart(const MissionRecord& record, AxisScale y_scale) {
  const std::vector<std::string>& names = record.objective_names;
  const std::vector<double>& values = record.objective_values;
  if (!names.empty() && names.size() != values.size()) {
    throw InvalidArgument("objectiveFigureSvg: " + std::to_string(names.size()) +
                          " objective names for " + std::to_string(values.size()) +
                          " objective values; expected one name per step");
  }
  LineChart chart;
  chart.title = "Objective over steps";
  chart.x_label = "step k";
  chart.y_scale = y_scale;
  chart.height = 420.0;  // room for the y label in words (objectiveAxisLabel)
  std::size_t current = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::string name =
        names.empty() ? (record.final_objective_name.empty() ? std::string("objective")
                                                             : record.final_objective_name)
                      : names[k];
    if (chart.series.empty() || chart.series[current].name != name) {
      // A phase whose objective came before continues that series after a break, so the
      // legend lists each objective once.
      const auto same = std::find_if(chart.series.begin(), chart.series.end(),
                                     [&](const LineSeries& series) { return series.name == name; });
      if (same == chart.series.end()) {
        chart.series.push_back({name, {}, false});
        current = chart.series.size() - 1;
      } else {
        current = static_cast<std::size_t>(same - chart.series.begin());
        chart.series[current].points.emplace_back(std::nan(""), std::nan(""));
      }
    }
    chart.series[current].points.emplace_back(static_cast<double>(k), values[k]);
  }
  if (chart.series.size() == 1) {
    chart.y_label = objectiveAxisLabel(chart.series.front().name);
  } else if (chart.series.empty()) {
    chart.y_label = record.final_objective_name.empty()
                        ? "objective"
                        : objectiveAxisLabel(record.final_objective_name);
  } else {
    chart.y_label = "objective value";
  }
  if (!record.scenario.empty()) chart.title += ": " + record.scenario + ", " + record.strategy;
  return chart;
}

std::string objectiveFigureSvg(const MissionRecord& record, AxisScale y_scale) {
  return lineChartSvg(objectiveChart(record, y_scale));
}

}  // namespace igmpc
