// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/path_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "igmpc/core/error.h"
#include "igmpc/report/plot_bounds.h"
#include "igmpc/report/target_uncertainty.h"
#include "igmpc/report/uncertainty_ellipse.h"
#include "svg_path_data.h"
#include "test_records.h"
#include "xml_checker.h"

namespace igmpc::report {
namespace {

using testing::attributeOf;
using testing::countOccurrences;

bool viewContains(const PathFigureView& view, double x, double y) {
  return x >= view.min_x && x <= view.max_x && y >= view.min_y && y <= view.max_y;
}

TEST(PathFigure, GeolocationFigureIsWellFormedWithOnePathPerRobotAndOneEllipsePerEstimate) {
  const MissionRecord record = testing::geolocationRecord();
  const std::string svg = pathFigureSvg(record);
  EXPECT_EQ(testing::xmlWellFormednessError(svg), "");
  EXPECT_EQ(countOccurrences(svg, "class=\"robot-path\""), 2);
  EXPECT_EQ(countOccurrences(svg, "class=\"estimated-path\""), 0);
  // Targets 0..2 have a final matrix; target 3 was never detected.
  EXPECT_EQ(countOccurrences(svg, "class=\"uncertainty-ellipse\""), 3);
  EXPECT_EQ(countOccurrences(svg, "class=\"target-estimate\""), 3);
  EXPECT_EQ(countOccurrences(svg, "class=\"target-truth\""), 4);
  EXPECT_EQ(countOccurrences(svg, "class=\"zone-initial\""), 3);
  EXPECT_EQ(countOccurrences(svg, "class=\"zone-final\""), 3);
  EXPECT_EQ(countOccurrences(svg, "class=\"zone-intermediate\""), 9);
  EXPECT_EQ(countOccurrences(svg, "class=\"path-start\""), 2);
  EXPECT_GE(countOccurrences(svg, "class=\"direction-arrow\""), 4);
  EXPECT_EQ(countOccurrences(svg, "class=\"working-area\""), 1);
  EXPECT_NE(svg.find("two_uavs_three_targets: mpc, N = 3"), std::string::npos);
  EXPECT_NE(svg.find("x (east) [m]"), std::string::npos);
  EXPECT_NE(svg.find("class=\"legend\""), std::string::npos);
}

TEST(PathFigure, SplamFigureDrawsTheEstimatedPathDashedBesideTheTrueOne) {
  const MissionRecord record = testing::splamRecord();
  const std::string svg = pathFigureSvg(record);
  EXPECT_EQ(testing::xmlWellFormednessError(svg), "");
  EXPECT_EQ(countOccurrences(svg, "class=\"robot-path\""), 1);
  EXPECT_EQ(countOccurrences(svg, "class=\"estimated-path\""), 1);
  EXPECT_NE(attributeOf(svg, "class=\"estimated-path\"", "stroke-dasharray"), "");
  EXPECT_EQ(attributeOf(svg, "class=\"robot-path\"", "stroke-dasharray"), "");
  EXPECT_EQ(countOccurrences(svg, "class=\"uncertainty-ellipse\""), 15);
  EXPECT_EQ(countOccurrences(svg, "class=\"target-truth\""), 20);
  EXPECT_EQ(countOccurrences(svg, "class=\"zone-initial\""), 0);
  EXPECT_NE(svg.find("robot 0 estimated"), std::string::npos);
}

TEST(PathFigure, EllipsesHaveTheCovarianceAxesAndRotationOnScreen) {
  const MissionRecord record = testing::geolocationRecord();
  const std::string svg = pathFigureSvg(record);
  double pixels_per_metre = 0.0;
  for (int t = 0; t < 3; ++t) {
    const TargetTrack& target = record.targets[static_cast<std::size_t>(t)];
    const UncertaintyEllipse expected = UncertaintyEllipse::fromCovariance(
        {0.0, 0.0}, *horizontalCovariance(target, "information"));
    const std::vector<std::string> tags = testing::startTags(
        svg, "ellipse",
        {"class=\"uncertainty-ellipse\"", "data-target=\"" + std::to_string(t) + "\""});
    ASSERT_EQ(tags.size(), 1u) << t;
    const std::string& tag = tags.front();
    const double rx = std::stod(attributeOf(tag, "<ellipse", "rx"));
    const double ry = std::stod(attributeOf(tag, "<ellipse", "ry"));
    EXPECT_NEAR(rx / ry, expected.semi_major / expected.semi_minor, 0.01) << t;
    if (t == 0) pixels_per_metre = rx / expected.semi_major;
    EXPECT_NEAR(rx / expected.semi_major, pixels_per_metre, 0.01) << t;  // One scale for all.
    const std::string transform = attributeOf(tag, "<ellipse", "transform");
    const double degrees = std::stod(transform.substr(transform.find('(') + 1));
    // Screen y points down, so a counter-clockwise world angle is a negative SVG rotation.
    EXPECT_NEAR(degrees, -expected.angle * 180.0 / std::numbers::pi, 0.01) << t;
  }
  EXPECT_GT(pixels_per_metre, 0.0);
}

TEST(PathFigure, EachTargetHasAnInsetWhereItsEllipseIsLegibleWithAScaleInMetres) {
  const MissionRecord record = testing::geolocationRecord();
  const std::string svg = pathFigureSvg(record);
  EXPECT_EQ(countOccurrences(svg, "class=\"ellipse-inset\""), 3);
  for (int t = 0; t < 3; ++t) {
    const TargetTrack& target = record.targets[static_cast<std::size_t>(t)];
    const UncertaintyEllipse expected = UncertaintyEllipse::fromCovariance(
        {0.0, 0.0}, *horizontalCovariance(target, "information"));
    const std::vector<std::string> tags = testing::startTags(
        svg, "ellipse", {"class=\"inset-ellipse\"", "data-target=\"" + std::to_string(t) + "\""});
    ASSERT_EQ(tags.size(), 1u) << t;
    const double rx = std::stod(attributeOf(tags.front(), "<ellipse", "rx"));
    const double ry = std::stod(attributeOf(tags.front(), "<ellipse", "ry"));
    EXPECT_GE(rx, 40.0) << "target " << t << ": its inset ellipse is too small to read";
    EXPECT_NEAR(rx / ry, expected.semi_major / expected.semi_minor, 0.01) << t;
  }
  // Every inset states its scale: a bar labelled in metres.
  EXPECT_EQ(countOccurrences(svg, "class=\"inset-scale\""), 3);
  const std::vector<std::string> labels =
      testing::startTags(svg, "text", {"class=\"inset-scale-label\""});
  ASSERT_EQ(labels.size(), 3u);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::size_t start = svg.find(labels[i]) + labels[i].size();
    const std::string text = svg.substr(start, svg.find('<', start) - start);
    EXPECT_EQ(text.substr(text.size() - 2), " m") << text;
  }
}

// Pixels per metre of the top view, from target 0's ellipse.
double topViewScale(const MissionRecord& record, const std::string& svg) {
  const UncertaintyEllipse ellipse = UncertaintyEllipse::fromCovariance(
      {0.0, 0.0}, *horizontalCovariance(record.targets[0], "information"));
  const std::vector<std::string> tags =
      testing::startTags(svg, "ellipse", {"class=\"uncertainty-ellipse\"", "data-target=\"0\""});
  return tags.empty() ? 0.0
                      : std::stod(attributeOf(tags.front(), "<ellipse", "rx")) / ellipse.semi_major;
}

TEST(PathFigure, EachGeolocationStepIsDrawnAsTheArcFlownThroughBothRecordedPoses) {
  const MissionRecord record = testing::geolocationRecord();
  const std::string svg = pathFigureSvg(record);
  const double scale = topViewScale(record, svg);
  ASSERT_GT(scale, 0.0);
  const double radii[2] = {160.0, 120.0};  // the circles the test record's UAVs fly [m]
  for (int i = 0; i < 2; ++i) {
    const RobotTrack& robot = record.robots[static_cast<std::size_t>(i)];
    const std::vector<testing::PathCommand> commands =
        testing::pathCommands(attributeOf(svg,
                                          "class=\"robot-path\" fill=\"none\" stroke=\"" +
                                              std::string(i == 0 ? "#0072B2" : "#D55E00"),
                                          "d"));
    ASSERT_EQ(commands.size(), robot.poses.size()) << i;  // M, then one arc per step
    ASSERT_EQ(commands[0].command, 'M');
    const double x0 = commands[0].numbers[0], y0 = commands[0].numbers[1];
    for (std::size_t k = 1; k < commands.size(); ++k) {
      const testing::PathCommand& arc = commands[k];
      ASSERT_EQ(arc.command, 'A') << i << " step " << k;
      ASSERT_EQ(arc.numbers.size(), 7u);
      EXPECT_NEAR(arc.numbers[0] / scale, radii[i], 0.05) << i << " step " << k;
      // Robot 0 circles counter-clockwise (sweep flag 0 on screen), robot 1 clockwise.
      EXPECT_EQ(arc.numbers[4], i == 0 ? 0.0 : 1.0) << i << " step " << k;
      // It ends on the recorded pose (y up in the world, down on screen); the scale read back
      // from a rounded ellipse is good to about 1e-4.
      const double dx = (robot.poses[k][0] - robot.poses[0][0]) * scale;
      const double dy = -(robot.poses[k][1] - robot.poses[0][1]) * scale;
      EXPECT_NEAR(arc.numbers[5] - x0, dx, 0.01 + 2e-4 * std::abs(dx)) << i << " step " << k;
      EXPECT_NEAR(arc.numbers[6] - y0, dy, 0.01 + 2e-4 * std::abs(dy)) << i << " step " << k;
    }
  }
}

TEST(PathFigure, ASplamRobotsStepsAreStraightAsItsModelMovesThem) {
  const std::string svg = pathFigureSvg(testing::splamRecord());
  const std::vector<testing::PathCommand> commands =
      testing::pathCommands(attributeOf(svg, "class=\"robot-path\"", "d"));
  ASSERT_EQ(commands.size(), testing::splamRecord().robots[0].poses.size());
  for (std::size_t k = 1; k < commands.size(); ++k) EXPECT_EQ(commands[k].command, 'L') << k;
}

TEST(PathFigure, StepTickIntervalGivesAtMostEightRoundTicks) {
  EXPECT_EQ(pathStepTickInterval(1), 1);
  EXPECT_EQ(pathStepTickInterval(8), 1);
  EXPECT_EQ(pathStepTickInterval(9), 2);
  EXPECT_EQ(pathStepTickInterval(40), 5);
  EXPECT_EQ(pathStepTickInterval(50), 10);
  EXPECT_EQ(pathStepTickInterval(500), 100);
  EXPECT_EQ(pathStepTickInterval(1000000), 200000);
}

TEST(PathFigure, PathsCarryStepTicksLabelledWithTheirStepThatNeverTouch) {
  const MissionRecord record = testing::geolocationRecord();  // 60 steps: a tick every 10
  const std::string svg = pathFigureSvg(record);
  EXPECT_NE(svg.find("step ticks every 10 (0-60)"), std::string::npos);
  const std::vector<std::string> labels = testing::startTags(svg, "text", {"class=\"step-label\""});
  EXPECT_EQ(countOccurrences(svg, "class=\"step-tick\""), static_cast<int>(labels.size()));
  int per_robot[2] = {0, 0};
  std::vector<std::pair<double, double>> places;
  for (const std::string& label : labels) {
    const std::size_t start = svg.find(label) + label.size();
    const std::string text = svg.substr(start, svg.find('<', start) - start);
    EXPECT_EQ(text, attributeOf(label, "<text", "data-step"));
    EXPECT_EQ(std::stoi(text) % 10, 0) << text;
    ++per_robot[std::stoi(attributeOf(label, "<text", "data-robot"))];
    places.emplace_back(std::stod(attributeOf(label, "<text", "x")),
                        std::stod(attributeOf(label, "<text", "y")));
  }
  // Robot 0 flies a 160 m circle in 60 steps of 30 m (about 1.8 turns), so some of its labels
  // would fall on earlier ones and are left out; robot 1 has room for more.
  EXPECT_GE(per_robot[0], 3);
  EXPECT_GE(per_robot[1], 3);
  EXPECT_LE(per_robot[0] + per_robot[1], 12);
  for (std::size_t a = 0; a < places.size(); ++a) {
    for (std::size_t b = a + 1; b < places.size(); ++b) {
      EXPECT_GE(std::hypot(places[a].first - places[b].first, places[a].second - places[b].second),
                15.9)
          << a << " " << b;
    }
  }
}

TEST(PathFigure, ZonesAreDrawnAsTheyShrankLighterBetweenTheInitialAndFinalOnes) {
  const MissionRecord record = testing::geolocationRecord();
  const std::string svg = pathFigureSvg(record);
  EXPECT_NE(svg.find("zones at steps 15, 30, 45"), std::string::npos);
  const double scale = topViewScale(record, svg);
  const std::string initial = attributeOf(svg, "class=\"zone-initial\"", "stroke-dasharray");
  const std::string final_dash = attributeOf(svg, "class=\"zone-final\"", "stroke-dasharray");
  for (const ZonesAtStep& at_step : record.intermediate_zones) {
    for (const ZoneRecord& zone : at_step.zones) {
      const std::vector<std::string> tags =
          testing::startTags(svg, "circle",
                             {"class=\"zone-intermediate\"",
                              "data-target=\"" + std::to_string(zone.target.value) + "\"",
                              "data-step=\"" + std::to_string(at_step.step) + "\""});
      ASSERT_EQ(tags.size(), 1u) << at_step.step << " " << zone.target.value;
      EXPECT_NEAR(std::stod(attributeOf(tags[0], "<circle", "r")) / scale, zone.radius, 0.05);
      // Lighter than the others, and dotted: distinct from both in black and white.
      EXPECT_LT(std::stod(attributeOf(tags[0], "<circle", "stroke-opacity")), 1.0);
      const std::string dash = attributeOf(tags[0], "<circle", "stroke-dasharray");
      EXPECT_NE(dash, "");
      EXPECT_NE(dash, initial);
      EXPECT_NE(dash, final_dash);
    }
  }
  // A record without them (version 3 or older, or SPLAM) draws none and lists none.
  MissionRecord old = record;
  old.intermediate_zones.clear();
  const std::string old_svg = pathFigureSvg(old);
  EXPECT_EQ(countOccurrences(old_svg, "zone-intermediate"), 0);
  EXPECT_EQ(old_svg.find("zones at steps"), std::string::npos);
  EXPECT_EQ(testing::xmlWellFormednessError(old_svg), "");
}

TEST(PathFigure, ASplamMapHasNoInsets) {
  EXPECT_EQ(countOccurrences(pathFigureSvg(testing::splamRecord()), "class=\"ellipse-inset\""), 0);
}

TEST(PathFigure, ViewContainsEveryPathPointTargetEstimateAndZone) {
  for (const MissionRecord& record : {testing::geolocationRecord(), testing::splamRecord()}) {
    const PathFigureView view = pathFigureView(record);
    for (const RobotTrack& robot : record.robots) {
      for (const auto& pose : robot.poses) EXPECT_TRUE(viewContains(view, pose[0], pose[1]));
      for (const auto& pose : robot.estimated_poses) {
        EXPECT_TRUE(viewContains(view, pose[0], pose[1]));
      }
    }
    for (const TargetTrack& target : record.targets) {
      EXPECT_TRUE(viewContains(view, target.truth[0], target.truth[1]));
      if (const auto estimate = finalEstimate(target)) {
        EXPECT_TRUE(viewContains(view, (*estimate)[0], (*estimate)[1]));
      }
    }
    std::vector<const std::vector<ZoneRecord>*> all{&record.initial_zones, &record.final_zones};
    for (const ZonesAtStep& at_step : record.intermediate_zones) all.push_back(&at_step.zones);
    for (const auto* zones : all) {
      for (const ZoneRecord& zone : *zones) {
        EXPECT_TRUE(viewContains(view, zone.centre_x - zone.radius, zone.centre_y - zone.radius));
        EXPECT_TRUE(viewContains(view, zone.centre_x + zone.radius, zone.centre_y + zone.radius));
      }
    }
    EXPECT_TRUE(view.shows_area) << record.mission;
    EXPECT_TRUE(viewContains(view, record.area_min_x, record.area_min_y));
    EXPECT_TRUE(viewContains(view, record.area_max_x, record.area_max_y));
  }
}

TEST(PathFigure, AreaFarLargerThanThePathsIsNotFramedNorDrawn) {
  MissionRecord record = testing::splamRecord();
  record.area_min_x = record.area_min_y = -1e18;  // WorkingArea's "unbounded" default.
  record.area_max_x = record.area_max_y = 1e18;
  EXPECT_FALSE(pathFigureView(record).shows_area);
  EXPECT_EQ(countOccurrences(pathFigureSvg(record), "class=\"working-area\""), 0);
  record.area_min_x = record.area_min_y = -1000.0;
  record.area_max_x = record.area_max_y = 1000.0;
  const PathFigureView view = pathFigureView(record);
  EXPECT_FALSE(view.shows_area);
  EXPECT_LT(view.max_x - view.min_x, 40.0);  // Clipped to the paths and features.
}

TEST(PathFigure, HugeZoneOfAnAlmostUnobservedTargetDoesNotShrinkTheView) {
  MissionRecord record = testing::splamRecord();
  const PathFigureView before = pathFigureView(record);
  record.final_zones.push_back({TargetId(19), 0.0, 0.0, 5000.0});
  const PathFigureView after = pathFigureView(record);
  EXPECT_DOUBLE_EQ(after.max_x - after.min_x, before.max_x - before.min_x);
}

TEST(PathFigure, TitleAndLabelsAreEscaped) {
  MissionRecord record = testing::geolocationRecord();
  record.scenario = "<script>alert('x')</script> & co";
  const std::string svg = pathFigureSvg(record);
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; co"),
            std::string::npos);
  EXPECT_EQ(testing::xmlWellFormednessError(svg), "");
}

TEST(PathFigure, MalformedRecordsAreRejectedWithAReason) {
  MissionRecord record = testing::geolocationRecord();
  record.robots[1].poses[4] = {1.0};
  EXPECT_THROW(pathFigureSvg(record), InvalidArgument);
  record = testing::geolocationRecord();
  record.targets[0].final_matrix = {1.0, 2.0, 3.0};
  EXPECT_THROW(pathFigureSvg(record), InvalidArgument);
  record = testing::geolocationRecord();
  record.targets[0].truth = {1.0};
  EXPECT_THROW(pathFigureSvg(record), InvalidArgument);
}

TEST(PathFigure, EmptyRecordStillGivesAWellFormedFigure) {
  const std::string svg = pathFigureSvg(MissionRecord{});
  EXPECT_EQ(testing::xmlWellFormednessError(svg), "");
  EXPECT_NE(svg.find("no paths recorded"), std::string::npos);
}

TEST(PathFigure, SameRecordGivesTheSameBytes) {
  EXPECT_EQ(pathFigureSvg(testing::splamRecord()), pathFigureSvg(testing::splamRecord()));
}

}  // namespace
}  // namespace igmpc::report
