// SPDX-License-Identifier: Apache-2.0
// Renders report.html pages in headless Chromium (Debian package `chromium`): the DOM the browser
// builds must hold every figure, robot path and ellipse, and a screenshot must not be blank.
// Registered with the ctest label "chromium". Set IGMPC_REPORT_OUTPUT_DIR to keep the pages and
// screenshots for a look.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string_view>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/report/line_chart.h"
#include "igmpc/report/path_figure.h"
#include "igmpc/report/run_report.h"
#include "igmpc/report/target_uncertainty.h"
#include "igmpc/report/text_file.h"
#include "svg_path_data.h"
#include "test_records.h"
#include "xml_checker.h"

namespace igmpc {
namespace {

namespace fs = std::filesystem;
using report::testing::countOccurrences;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `command` through /bin/sh; returns its exit status.
int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The parts joined (instead of `"literal" + std::string` chains, which trip GCC 12's
/// -Wrestrict false positive).
std::string join(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view part : parts) out += part;
  return out;
}

std::string quoted(const fs::path& path) { return join({"'", path.string(), "'"}); }

// A script the test adds to a page: the rendered boxes of the path figure's step labels.
constexpr std::string_view kStepLabelProbe = R"(<script>
window.addEventListener('load', () => {
  const figure = document.querySelector('svg.path-figure');
  const boxes = [...(figure ? figure.querySelectorAll('text.step-label') : [])].map(
      (label) => label.getBBox());
  // No less-than sign or ampersand here: the page must stay well-formed XML for xmllint.
  const apart = (p, q) => p.x >= q.x + q.width || q.x >= p.x + p.width ||
      p.y >= q.y + q.height || q.y >= p.y + p.height;
  let overlaps = 0;
  boxes.forEach((p, a) => boxes.slice(a + 1).forEach((q) => { if (!apart(p, q)) ++overlaps; }));
  const result = document.createElement('p');
  result.id = 'step-label-probe';
  result.textContent = 'labels ' + boxes.length + ' overlaps ' + overlaps;
  document.body.appendChild(result);
});
</script>
)";

class ChromiumReport : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* keep = std::getenv("IGMPC_REPORT_OUTPUT_DIR"); keep != nullptr && *keep) {
      directory_ = keep;
      keep_ = true;
      fs::create_directories(directory_);
    } else {
      char pattern[] = "/tmp/igmpc-chromium-XXXXXX";
      ASSERT_NE(mkdtemp(pattern), nullptr);
      directory_ = pattern;
    }
  }
  void TearDown() override {
    if (!keep_) fs::remove_all(directory_);
  }

  /// Headless Chromium with a fresh profile, no network services, under a 100 s guard.
  std::string chromium(const std::string& name, const std::string& arguments) const {
    const fs::path profile = directory_ / ("profile-" + name);
    fs::remove_all(profile);
    fs::create_directories(profile);
    return join(
        {"timeout 100 chromium --headless --no-sandbox --disable-gpu --disable-quic "
         "--no-first-run --disable-background-networking --disable-component-update "
         "--disable-sync --hide-scrollbars --user-data-dir=",
         quoted(profile), " ", arguments});
  }

  /// Writes the page, renders it, and checks the browser's DOM against the record.
  void checkRendered(const std::string& name, const MissionRecord& record,
                     const ReportExtras& extras, int extra_figures) {
    const fs::path page = directory_ / (name + ".html");
    std::string html = runReportHtml(record, extras);
    // After layout, the browser measures the step labels it drew: how many, and how many pairs
    // overlap (their boxes intersect), written into the DOM that --dump-dom prints.
    html.insert(html.rfind("</body>"), kStepLabelProbe);
    writeTextFile(page.string(), html);
    writeTextFile((directory_ / (name + "-paths.svg")).string(), pathFigureSvg(record));

    // The page and the standalone figure are XML as well as HTML: libxml2 agrees.
    EXPECT_EQ(
        run(join({"xmllint --noout ", quoted(page), " 2>", quoted(directory_ / "xmllint.log")})), 0)
        << readFile(directory_ / "xmllint.log");
    EXPECT_EQ(run(join({"xmllint --noout ", quoted(directory_ / (name + "-paths.svg"))})), 0);

    const fs::path dom = directory_ / (name + "-dom.html");
    const fs::path log = directory_ / (name + "-chromium.log");
    ASSERT_EQ(run(chromium(name, join({"--dump-dom 'file://", page.string(), "' >", quoted(dom),
                                       " 2>", quoted(log)}))),
              0)
        << readFile(log);
    const std::string rendered = readFile(dom);
    int ellipses = 0;
    for (const TargetTrack& target : record.targets) {
      if (report::finalEstimate(target) && !target.final_matrix.empty() &&
          report::horizontalCovariance(target, record.matrix_kind)) {
        ++ellipses;
      }
    }
    int estimated_paths = 0;
    for (const RobotTrack& robot : record.robots) estimated_paths += !robot.estimated_poses.empty();
    EXPECT_EQ(countOccurrences(rendered, "<svg "), 2 + extra_figures) << name;
    EXPECT_EQ(countOccurrences(rendered, "class=\"robot-path\""),
              static_cast<int>(record.robots.size()))
        << name;
    EXPECT_EQ(countOccurrences(rendered, "class=\"estimated-path\""), estimated_paths) << name;
    EXPECT_EQ(countOccurrences(rendered, "class=\"uncertainty-ellipse\""), ellipses) << name;
    EXPECT_GT(ellipses, 0) << name;
    // The zones as they shrank: every intermediate zone of the record.
    std::size_t intermediate = 0;
    for (const ZonesAtStep& at_step : record.intermediate_zones) {
      intermediate += at_step.zones.size();
    }
    EXPECT_EQ(countOccurrences(rendered, "class=\"zone-intermediate\""),
              static_cast<int>(intermediate))
        << name;
    if (record.mission == "geolocation") {
      EXPECT_GT(intermediate, 0u) << name;
    }
    // Axes in words with units; a geolocation figure's ellipses legible in their insets, each
    // with a scale in metres (a 95% ellipse is a few pixels in the top view).
    EXPECT_NE(rendered.find(record.mission == "geolocation" ? "x (east) [m]" : "x [m]"),
              std::string::npos)
        << name;
    if (record.mission == "geolocation") {
      const std::vector<std::string> insets =
          report::testing::startTags(rendered, "ellipse", {"class=\"inset-ellipse\""});
      EXPECT_EQ(static_cast<int>(insets.size()), ellipses) << name;
      for (const std::string& inset : insets) {
        EXPECT_GE(std::stod(report::testing::attributeOf(inset, "<ellipse", "rx")), 40.0)
            << name << ": " << inset;
      }
      EXPECT_EQ(countOccurrences(rendered, "class=\"inset-scale-label\""), ellipses) << name;
      // Each UAV's steps are arcs (a step at zero roll is a line), one per step, as the browser
      // parsed them.
      for (const std::string& path :
           report::testing::startTags(rendered, "path", {"class=\"robot-path\""})) {
        const std::vector<report::testing::PathCommand> commands =
            report::testing::pathCommands(report::testing::attributeOf(path, "<path", "d"));
        ASSERT_FALSE(commands.empty()) << name;
        EXPECT_EQ(commands.size(), static_cast<std::size_t>(record.steps) + 1) << name;
        const auto arcs = std::count_if(commands.begin(), commands.end(),
                                        [](const auto& c) { return c.command == 'A'; });
        EXPECT_GE(arcs, record.steps / 3) << name << ": " << path.substr(0, 200);
      }
    }
    // Step ticks the browser laid out, none overlapping another.
    const std::string probe = "<p id=\"step-label-probe\">";
    const std::size_t at = rendered.find(probe);
    ASSERT_NE(at, std::string::npos) << name;
    int labels = -1, overlaps = -1;
    ASSERT_EQ(std::sscanf(rendered.c_str() + at + probe.size(), "labels %d overlaps %d", &labels,
                          &overlaps),
              2)
        << rendered.substr(at, 80);
    EXPECT_GE(labels, 3) << name;
    EXPECT_EQ(labels, countOccurrences(rendered, "class=\"step-label\""));
    EXPECT_EQ(overlaps, 0) << name;
    // Summary, targets and robots, then the caller's parameters and tables.
    EXPECT_EQ(countOccurrences(rendered, "<table"),
              3 + (extras.parameters.empty() ? 0 : 1) + static_cast<int>(extras.tables.size()))
        << name;

    const fs::path png = directory_ / (name + ".png");
    fs::remove(png);
    ASSERT_EQ(
        run(chromium(name, join({"--screenshot=", quoted(png), " --window-size=1200,1600 'file://",
                                 page.string(), "' >", quoted(log), " 2>&1"}))),
        0)
        << readFile(log);
    ASSERT_TRUE(fs::exists(png)) << readFile(log);
    const std::string image = readFile(png);
    EXPECT_EQ(image.substr(0, 8), "\x89PNG\r\n\x1a\n");
    // A blank 1200 x 1600 page compresses to a few KB; figures, tables and text are far more.
    EXPECT_GT(image.size(), 40u * 1024u) << name;
  }

  fs::path directory_;
  bool keep_ = false;
};

/// A tiny geolocation mission run by the core: two UAVs, three targets, 25 steps of MPC, N = 2.
MissionRecord tinyGeolocationMission() {
  GeolocationMissionConfig config;
  config.name = "tiny_geolocation";
  config.steps = 25;
  config.seed = 11;
  config.planner.strategy = Strategy::kMpc;
  config.planner.horizon = 2;
  config.safety_distance = 15.0;
  config.area.min_corner = Eigen::Vector2d(-600.0, -600.0);
  config.area.max_corner = Eigen::Vector2d(600.0, 600.0);
  const std::vector<double> rolls = {-0.5, -0.25, 0.0, 0.25, 0.5};
  for (int i = 0; i < 2; ++i) {
    GeolocationUavConfig uav;
    uav.id = RobotId(i);
    uav.initial_pose = {i == 0 ? -250.0 : 250.0, i == 0 ? -150.0 : 150.0, i == 0 ? 100.0 : 130.0,
                        i == 0 ? 0.0 : std::numbers::pi, 0.0};
    uav.roll_options = rolls;
    uav.fixed_roll = 0.25;
    config.uavs.push_back(uav);
  }
  const double targets[3][2] = {{-60.0, 40.0}, {90.0, -30.0}, {20.0, 150.0}};
  for (int t = 0; t < 3; ++t) {
    GeolocationTargetConfig target;
    target.id = TargetId(t);
    target.position = Eigen::Vector3d(targets[t][0], targets[t][1], 0.0);
    config.targets.push_back(target);
  }
  return runGeolocationMission(config);
}

TEST_F(ChromiumReport, SyntheticGeolocationPageRendersEveryPathAndEllipse) {
  ReportExtras extras;
  extras.parameters = {{"targets", "4"}, {"camera half field of view", "15 deg"}};
  LineChart chart;
  chart.title = "Ratio against N";
  chart.x_label = "horizon N";
  chart.y_label = "Ratio";
  chart.series = {{"50 steps",
                   {{1, 1}, {2, 2.2}, {3, 3.1}, {4, 3.8}, {5, 4.26}},
                   true,
                   {0.0, 0.2, 0.3, 0.3, 0.4}},
                  {"500 steps", {{1, 1}, {2, 1.1}, {3, 1.15}, {4, 1.2}, {5, 1.22}}, true}};
  chart.reference_y = 1.0;
  chart.reference_label = "Ratio = 1";
  extras.figures.push_back({"Ratio of MPC to greedy information against N", lineChartSvg(chart)});
  checkRendered("synthetic-geolocation", report::testing::geolocationRecord(), extras, 1);
  // The ratio chart's error bars reach the browser: four (greedy's point has none).
  const std::string rendered = readFile(directory_ / "synthetic-geolocation-dom.html");
  EXPECT_EQ(countOccurrences(rendered, "class=\"error-bar\""), 4);
}

TEST_F(ChromiumReport, SyntheticSplamPageRendersTheEstimatedPath) {
  checkRendered("synthetic-splam", report::testing::splamRecord(), {}, 0);
}

TEST_F(ChromiumReport, PageOfAMissionRunByTheCoreRenders) {
  const MissionRecord record = tinyGeolocationMission();
  ASSERT_EQ(record.robots.size(), 2u);
  checkRendered("tiny-geolocation-mission", record, {}, 0);
}

}  // namespace
}  // namespace igmpc
