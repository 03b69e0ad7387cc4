// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/run_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "igmpc/core/error.h"
#include "igmpc/report/experiment_report.h"
#include "igmpc/report/line_chart.h"
#include "igmpc/report/text_file.h"
#include "test_records.h"
#include "xml_checker.h"

namespace igmpc {
namespace {

using report::testing::countOccurrences;

ReportExtras someExtras() {
  ReportExtras extras;
  extras.parameters = {{"noise level", "0.0175 rad"}, {"targets", "3"}};
  extras.tables.push_back({"Ratio", {"N", "ratio"}, {{"1", "1"}, {"5", "4.26"}}});
  LineChart chart;
  chart.series = {{"a", {{0, 1}, {1, 2}}, true}};
  extras.figures.push_back({"A chart", lineChartSvg(chart)});
  extras.notes = "First paragraph.\n\nSecond & last.";
  return extras;
}

TEST(RunReport, PageIsSelfContainedWellFormedAndHasTheFiguresAndTables) {
  const MissionRecord record = report::testing::geolocationRecord();
  const std::string html = runReportHtml(record, someExtras());
  EXPECT_EQ(report::testing::xmlWellFormednessError(html), "");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(countOccurrences(html, "<svg "), 3);  // Paths, objective, one extra.
  EXPECT_EQ(countOccurrences(html, "class=\"robot-path\""), 2);
  EXPECT_EQ(countOccurrences(html, "class=\"uncertainty-ellipse\""), 3);
  EXPECT_EQ(countOccurrences(html, "<script"), 0);
  EXPECT_EQ(countOccurrences(html, "http://"), countOccurrences(html, "xmlns=\"http://"));
  EXPECT_EQ(countOccurrences(html, "https://"), 0);
  EXPECT_EQ(countOccurrences(html, "<link"), 0);
  for (const char* text :
       {">horizon doublings<", ">2<", ">min_eigenvalue(information) = ", ">noise level<",
        ">0.0175 rad<", ">Second &amp; last.<", "A chart</figcaption>", ">not detected<",
        ">planning time mean / max<"}) {
    EXPECT_NE(html.find(text), std::string::npos) << text;
  }
}

TEST(RunReport, TopViewCaptionNamesTheArcsTheStepTicksAndTheIntermediateZones) {
  const std::string html = runReportHtml(report::testing::geolocationRecord());
  EXPECT_NE(html.find("Paths seen from above, each step the arc the UAV flew, ticked and "
                      "numbered every 10 steps."),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("lighter dotted circles the zones at the steps the legend names"),
            std::string::npos);
  const std::string splam = runReportHtml(report::testing::splamRecord());
  EXPECT_NE(splam.find("Paths seen from above, ticked and numbered every 50 steps."),
            std::string::npos);
  EXPECT_EQ(splam.find("lighter dotted"), std::string::npos);
}

TEST(RunReport, FigureIdsAreUniqueOnThePage) {
  const std::string html = runReportHtml(report::testing::splamRecord(), someExtras());
  std::set<std::string> ids;
  int count = 0;
  for (std::size_t at = html.find(" id=\""); at != std::string::npos;
       at = html.find(" id=\"", at + 1)) {
    const std::size_t start = at + 5;
    ids.insert(html.substr(start, html.find('"', start) - start));
    ++count;
  }
  EXPECT_GT(count, 2);
  EXPECT_EQ(static_cast<int>(ids.size()), count);
}

TEST(RunReport, TargetTableHasErrorAndStandardDeviations) {
  const MissionRecord record = report::testing::geolocationRecord();
  const ReportTable table = targetTable(record);
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(table.header.size(), 6u);
  EXPECT_EQ(table.rows[0][0], "0");
  EXPECT_EQ(table.rows[0][1], "(-50, 30, 0)");
  // Target 0's covariance has variance 100 vertically: stddev z = 10.
  EXPECT_NE(table.rows[0][5].find(", 10)"), std::string::npos) << table.rows[0][5];
  EXPECT_EQ(table.rows[3][2], "not detected");
}

TEST(RunReport, SameRecordGivesTheSameBytes) {
  const MissionRecord record = report::testing::splamRecord();
  EXPECT_EQ(runReportHtml(record), runReportHtml(record));
}

TEST(RunReport, ScenarioTextIsEscapedEverywhere) {
  MissionRecord record = report::testing::splamRecord();
  record.scenario = "</title><script>x()</script>";
  const std::string html = runReportHtml(record);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_EQ(report::testing::xmlWellFormednessError(html), "");
}

TEST(RunReport, MalformedExtrasAreRejected) {
  ReportExtras extras;
  extras.tables.push_back({"bad", {"a", "b"}, {{"1"}}});
  EXPECT_THROW(runReportHtml(report::testing::splamRecord(), extras), InvalidArgument);
  extras.tables.clear();
  extras.figures.push_back({"not svg", "<div>hi</div>"});
  EXPECT_THROW(runReportHtml(report::testing::splamRecord(), extras), InvalidArgument);
}

TEST(ExperimentReport, ShowsParametersTablesAndFigures) {
  const ReportExtras extras = someExtras();
  const std::string html = experimentReportHtml("Table 2 <replication>", extras.parameters,
                                                extras.tables, extras.figures);
  EXPECT_EQ(report::testing::xmlWellFormednessError(html), "");
  EXPECT_NE(html.find("<title>Table 2 &lt;replication&gt;</title>"), std::string::npos);
  EXPECT_EQ(countOccurrences(html, "<svg "), 1);
  EXPECT_EQ(countOccurrences(html, "<table"), 2);
  EXPECT_NE(html.find("Figure 1. A chart"), std::string::npos);
}

TEST(ExperimentReport, LinksTheFilesBesideItAndRefusesPathsOutOfItsFolder) {
  const ReportExtras extras = someExtras();
  const std::string html =
      experimentReportHtml("Table 2", extras.parameters, extras.tables, extras.figures,
                           {{"results.csv", "results.csv"}, {"a & b.json", "runs/a&b.json"}});
  EXPECT_EQ(report::testing::xmlWellFormednessError(html), "");
  EXPECT_NE(html.find("<a href=\"results.csv\">results.csv</a>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"runs/a&amp;b.json\">a &amp; b.json</a>"), std::string::npos);
  for (const char* outside : {"/etc/passwd", "javascript:alert(1)", "../secret", "a/../../b", ""}) {
    EXPECT_THROW(experimentReportHtml("t", {}, {}, {}, {{"x", outside}}), InvalidArgument)
        << outside;
  }
}

TEST(ExperimentReport, TableCellsWithAPathAreLinksAndBadLinksAreRefused) {
  ReportTable index{"Every trial",
                    {"variant", "trial 0"},
                    {{"N = 2", "paths"}, {"N = 3", "-"}},
                    {{"", "trials/paths-mpc-N2-trial0.svg"}, {}}};
  const std::string html = experimentReportHtml("Table 2", {}, {index}, {});
  EXPECT_EQ(report::testing::xmlWellFormednessError(html), "");
  EXPECT_NE(html.find("<td><a href=\"trials/paths-mpc-N2-trial0.svg\">paths</a></td>"),
            std::string::npos)
      << html;
  EXPECT_EQ(countOccurrences(html, "<a href="), 1);  // cells without a path stay text
  for (const char* outside : {"/etc/passwd", "javascript:alert(1)", "../secret"}) {
    ReportTable bad = index;
    bad.links[0][1] = outside;
    EXPECT_THROW(experimentReportHtml("t", {}, {bad}, {}), InvalidArgument) << outside;
  }
  ReportTable ragged = index;
  ragged.links.pop_back();  // links for one row of two
  EXPECT_THROW(experimentReportHtml("t", {}, {ragged}, {}), InvalidArgument);
}

class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/igmpc-report-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    directory_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::filesystem::path directory_;
};

TEST_F(TextFileTest, WritesCreatesParentsOverwritesAndLeavesNoTemporary) {
  const std::filesystem::path path = directory_ / "nested" / "report.html";
  writeTextFile(path.string(), "first");
  EXPECT_EQ(read(path), "first");
  writeTextFile(path.string(), std::string("second\0binary", 13));
  EXPECT_EQ(read(path), std::string("second\0binary", 13));
  int files = 0;
  for ([[maybe_unused]] const auto& entry :
       std::filesystem::directory_iterator(path.parent_path())) {
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST_F(TextFileTest, FailureNamesThePath) {
  std::filesystem::create_directories(directory_ / "taken");
  try {
    writeTextFile((directory_ / "taken").string(), "x");  // A directory is in the way.
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("taken"), std::string::npos) << error.what();
  }
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(directory_))
    ++files;
  EXPECT_EQ(files, 1);  // The temporary was removed.
}

}  // namespace
}  // namespace igmpc
