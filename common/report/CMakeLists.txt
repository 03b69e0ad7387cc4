# SPDX-License-Identifier: Apache-2.0
# igmpc::report: SVG figures and self-contained HTML reports of runs and experiments. Links the
# core only (it reads MissionRecord); writes files but never prints.
add_library(igmpc_report
  igmpc/report/axis_ticks.cc
  igmpc/report/experiment_report.cc
  igmpc/report/flown_arc.cc
  igmpc/report/html_page.cc
  igmpc/report/line_chart.cc
  igmpc/report/markdown_table.cc
  igmpc/report/number_format.cc
  igmpc/report/objective_figure.cc
  igmpc/report/path_figure.cc
  igmpc/report/plot_bounds.cc
  igmpc/report/run_report.cc
  igmpc/report/svg_writer.cc
  igmpc/report/target_uncertainty.cc
  igmpc/report/text_escaping.cc
  igmpc/report/text_file.cc
  igmpc/report/uncertainty_ellipse.cc
)
add_library(igmpc::report ALIAS igmpc_report)
target_include_directories(igmpc_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(igmpc_report PUBLIC igmpc::core PRIVATE $<BUILD_INTERFACE:igmpc_warnings>)
