// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/path_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "igmpc/core/error.h"
#include "igmpc/report/plot_bounds.h"
#include "igmpc/report/target_uncertainty.h"
#include "igmpc/report/uncertainty_ellipse.h"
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
    for (const auto* zones : {&record.initial_zones, &record.final_zones}) {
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
