# SPDX-License-Identifier: Apache-2.0
# Unit tests of igmpc::report: geometry, escaping, well-formed SVG/HTML and their content.
add_library(igmpc_report_test_support STATIC svg_path_data.cc test_records.cc xml_checker.cc)
target_include_directories(igmpc_report_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(igmpc_report_test_support PUBLIC igmpc::core PRIVATE igmpc_warnings)

if(IGMPC_UNIT_TESTS)
  add_executable(igmpc_report_tests
    flown_arc_test.cc
    geometry_test.cc
    line_chart_test.cc
    path_figure_test.cc
    run_report_test.cc
    text_format_test.cc
  )
  target_link_libraries(igmpc_report_tests PRIVATE igmpc::report igmpc_report_test_support
                        GTest::gtest_main igmpc_warnings)
  gtest_discover_tests(igmpc_report_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

# Renders report pages in headless Chromium and checks them with xmllint (Debian packages
# chromium and libxml2-utils, both in deploy/bootstrap.sh). Chromium can take seconds to start.
add_executable(igmpc_report_chromium_tests chromium_report_test.cc)
target_link_libraries(igmpc_report_chromium_tests PRIVATE igmpc::report
                      igmpc_report_test_support GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_report_chromium_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS chromium TIMEOUT 120)
