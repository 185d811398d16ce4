// The draw list alone: no GL and no font file (a stand-in measures text).
#include "render/phase_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

#include <gtest/gtest.h>

#include "render/time_series.hpp"
#include "sim/base/errors.hpp"
#include "test_recordings.hpp"

namespace swarmbox::render {
namespace {

class FixedWidthText : public TextMeasure {
 public:
  double width_px(std::string_view utf8, double size_px) const override {
    return 0.6 * size_px * static_cast<double>(utf8.size());
  }
};

bool has_label(const DrawList& list, const std::string& text) {
  return std::any_of(list.labels.begin(), list.labels.end(),
                     [&](const Label& l) { return l.text == text; });
}

TEST(PhasePlot, DrawsOneStartMarkerPerRobotAndDashesOnlyAvoidance) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  const DrawList list =
      build_phase_plot(rec, testing::scene_with_obstacles(), {}, FixedWidthText{});
  int markers = 0, dashed = 0, dashed_in_robot_1_colour = 0;
  for (const Shape& shape : list.data) {
    if (const auto* c = std::get_if<Circle>(&shape); c && c->radius_in_pixels) ++markers;
    if (const auto* l = std::get_if<Polyline>(&shape); l && l->stroke.dash) {
      ++dashed;
      if (l->stroke.colour == robot_colour(1, 3)) ++dashed_in_robot_1_colour;
      for (Point p : l->points) EXPECT_LT(std::abs(p.x), 2.6) << "dash outside avoidance";
    }
  }
  EXPECT_EQ(markers, 3);
  EXPECT_EQ(dashed, 1);
  EXPECT_EQ(dashed_in_robot_1_colour, 1);
}

TEST(PhasePlot, EverythingDrawnFitsInsideTheAxesWithEqualAspect) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  const DrawList list =
      build_phase_plot(rec, testing::scene_with_obstacles(), {}, FixedWidthText{});
  const Viewport& v = list.viewport;
  EXPECT_NEAR(v.scale_x(), v.scale_y(), 1e-9);
  const PixelRect& plot = v.pixels();
  EXPECT_GT(plot.left, 0.0);
  EXPECT_LT(plot.right, 1200.0);
  for (const RobotSample& s : rec.samples) {
    const Point p = v.to_pixel({s.x, s.y});
    EXPECT_GT(p.x, plot.left + 5);
    EXPECT_LT(p.x, plot.right - 5);
    EXPECT_GT(p.y, plot.top + 5);
    EXPECT_LT(p.y, plot.bottom - 5);
  }
  const Point obstacle_top = v.to_pixel({0.0, 1.5});
  EXPECT_GT(obstacle_top.y, plot.top);
}

TEST(PhasePlot, LabelsTheAxesTitleAndRobots) {
  const RenderScene scene = testing::scene_with_obstacles();
  const DrawList list =
      build_phase_plot(testing::three_robots_past_an_obstacle(), scene, {}, FixedWidthText{});
  EXPECT_TRUE(has_label(list, "x [m]"));
  EXPECT_TRUE(has_label(list, "y [m]"));
  EXPECT_TRUE(has_label(list, scene.title));
  EXPECT_TRUE(has_label(list, "robot 0"));
  EXPECT_TRUE(has_label(list, "robot 2"));
  EXPECT_TRUE(has_label(list, "avoidance mode"));
  EXPECT_TRUE(has_label(list, "obstacle"));
  EXPECT_TRUE(has_label(list, "0"));  // a tick at the origin
}

TEST(PhasePlot, TheLegendSitsRightOfTheAxesNeverOverTheData) {
  const DrawList list = build_phase_plot(testing::three_robots_past_an_obstacle(),
                                         testing::scene_with_obstacles(), {}, FixedWidthText{});
  const PixelRect& plot = list.viewport.pixels();
  for (const std::string text : {"robot 0", "robot 2", "start", "final pose", "obstacle"}) {
    const auto label = std::find_if(list.labels.begin(), list.labels.end(),
                                    [&](const Label& l) { return l.text == text; });
    ASSERT_NE(label, list.labels.end()) << text;
    EXPECT_GT(label->at.x, plot.right) << text;
    EXPECT_LT(label->at.x + FixedWidthText{}.width_px(text, label->size_px), 1200.0) << text;
  }
}

TEST(PhasePlot, OneSampleStillShowsStartsAndFinalPoses) {
  Recording rec;
  rec.robot_count = 2;
  rec.time = {0.0};
  rec.samples = {{1.0, 2.0, 0.0}, {3.0, 2.0, 1.0}};
  const DrawList list = build_phase_plot(rec, {}, {}, FixedWidthText{});
  int markers = 0, footprints = 0;
  for (const Shape& shape : list.data)
    if (const auto* c = std::get_if<Circle>(&shape)) (c->radius_in_pixels ? markers : footprints)++;
  EXPECT_EQ(markers, 2);
  EXPECT_EQ(footprints, 2);
}

TEST(PhasePlot, ManyRobotsGetAColourBarInsteadOfAList) {
  Recording rec;
  rec.robot_count = 50;
  rec.time = {0.0, 1.0};
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 50; ++i) rec.samples.push_back({i * 1.0 + k, k * 0.5, 0.0});
  const DrawList list = build_phase_plot(rec, {}, {}, FixedWidthText{});
  EXPECT_FALSE(has_label(list, "robot 0"));
  EXPECT_TRUE(has_label(list, "robot id"));
  EXPECT_TRUE(has_label(list, "49"));
  EXPECT_NE(robot_colour(0, 50), robot_colour(49, 50));
}

TEST(PhasePlot, RejectsEmptyRecordingsAndUnusableSizes) {
  EXPECT_THROW(build_phase_plot(Recording{}, {}, {}, FixedWidthText{}), InputError);
  Recording missing_samples = testing::three_robots_past_an_obstacle();
  missing_samples.samples.pop_back();
  EXPECT_THROW(build_phase_plot(missing_samples, {}, {}, FixedWidthText{}), InputError);
  RenderOptions tiny;
  tiny.width = 50;
  try {
    build_phase_plot(testing::three_robots_past_an_obstacle(), {}, tiny, FixedWidthText{});
    FAIL() << "no error for width 50";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("width"), std::string::npos) << e.what();
  }
}

TEST(PhasePlot, NonFiniteSamplesAreLeftOutNotDrawnAtInfinity) {
  Recording rec = testing::three_robots_past_an_obstacle();
  rec.samples[0].x = std::numeric_limits<double>::quiet_NaN();  // robot 0's start
  const DrawList list = build_phase_plot(rec, {}, {}, FixedWidthText{});
  int markers = 0;
  for (const Shape& shape : list.data) {
    if (const auto* c = std::get_if<Circle>(&shape); c && c->radius_in_pixels) ++markers;
    if (const auto* l = std::get_if<Polyline>(&shape)) {
      for (Point p : l->points) {
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
      }
    }
  }
  EXPECT_EQ(markers, 2);
  EXPECT_TRUE(std::isfinite(list.viewport.scale_x()));
}

TEST(TimeSeries, FormationErrorIsOnALogAxisWithPowerOfTenTicks) {
  const DrawList list =
      build_formation_error_plot(testing::three_robots_past_an_obstacle(),
                                 testing::scene_with_obstacles(), {}, FixedWidthText{});
  EXPECT_TRUE(has_label(list, "formation error [m]"));
  EXPECT_TRUE(has_label(list, "10"));
  EXPECT_TRUE(has_label(list,
                        "\xE2\x88\x92"
                        "1"));  // the exponent of 10^-1
  // 2 exp(-t/2) from 2 down to 0.013 m: the y axis spans log10 of that.
  EXPECT_LT(list.viewport.world().y_min, std::log10(0.0135));
  EXPECT_GT(list.viewport.world().y_max, std::log10(2.0));
}

TEST(TimeSeries, HeadingsWrapAndBreakTheLineAtTheWrap) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
  Recording rec;
  rec.robot_count = 1;
  for (int k = 0; k <= 100; ++k) {  // one full turn: wraps once
    rec.time.push_back(k * 0.1);
    rec.samples.push_back({0, 0, -3.0 + 2 * std::numbers::pi * k / 100});
  }
  const DrawList list = build_headings_plot(rec, {}, {}, FixedWidthText{});
  int robot_lines = 0;
  for (const Shape& shape : list.data)
    if (const auto* l = std::get_if<Polyline>(&shape); l && l->stroke.colour == robot_colour(0, 1))
      ++robot_lines;
  EXPECT_EQ(robot_lines, 2);
  EXPECT_TRUE(has_label(list, "\xCF\x80"));  // a tick labelled pi
}

TEST(TimeSeries, RejectsAMissingFormationErrorSeries) {
  Recording rec = testing::three_robots_past_an_obstacle();
  rec.formation_error.clear();
  EXPECT_THROW(build_formation_error_plot(rec, {}, {}, FixedWidthText{}), InputError);
}

}  // namespace
}  // namespace swarmbox::render
