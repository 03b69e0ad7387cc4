# SPDX-License-Identifier: Apache-2.0
# igmpc::report: SVG figures and self-contained HTML reports of runs and experiments. Links the
# core only (it reads MissionRecord); writes files but never prints.
add_library(igmpc_report
  axis_ticks.cc
  experiment_report.cc
  html_page.cc
  line_chart.cc
  markdown_table.cc
  number_format.cc
  objective_figure.cc
  path_figure.cc
  plot_bounds.cc
  run_report.cc
  svg_writer.cc
  target_uncertainty.cc
  text_escaping.cc
  text_file.cc
  uncertainty_ellipse.cc
)
add_library(igmpc::report ALIAS igmpc_report)
target_link_libraries(igmpc_report PUBLIC igmpc::core PRIVATE $<BUILD_INTERFACE:igmpc_warnings>)
