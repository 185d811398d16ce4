#include "render/viewport.hpp"

#include <gtest/gtest.h>

namespace swarmbox::render {
namespace {

TEST(Viewport, KnownWorldPointsLandOnKnownPixels) {
  // 10 m x 5 m into 1000 x 500 px: exactly 100 px/m, no slack.
  const Viewport v =
      Viewport::fit_equal_aspect(Box{0, 0, 10, 5}, PixelRect{100, 50, 1100, 550}, 0.0);
  EXPECT_DOUBLE_EQ(v.scale_x(), 100.0);
  EXPECT_DOUBLE_EQ(v.scale_y(), 100.0);
  const Point origin = v.to_pixel({0, 0});
  EXPECT_DOUBLE_EQ(origin.x, 100.0);
  EXPECT_DOUBLE_EQ(origin.y, 550.0);  // world y up = pixel y down
  const Point corner = v.to_pixel({10, 5});
  EXPECT_DOUBLE_EQ(corner.x, 1100.0);
  EXPECT_DOUBLE_EQ(corner.y, 50.0);
  const Point middle = v.to_pixel({2.5, 1});
  EXPECT_DOUBLE_EQ(middle.x, 350.0);
  EXPECT_DOUBLE_EQ(middle.y, 450.0);
  const Point back = v.to_world({350, 450});
  EXPECT_DOUBLE_EQ(back.x, 2.5);
  EXPECT_DOUBLE_EQ(back.y, 1.0);
}

void expect_equal_aspect_and_inside(const Box& data, const PixelRect& area, double padding) {
  const Viewport v = Viewport::fit_equal_aspect(data, area, padding);
  EXPECT_NEAR(v.scale_x(), v.scale_y(), 1e-9 * v.scale_x());
  const Point low = v.to_pixel({data.x_min, data.y_min});
  const Point high = v.to_pixel({data.x_max, data.y_max});
  EXPECT_GE(low.x, area.left + padding - 1e-6);
  EXPECT_LE(high.x, area.right - padding + 1e-6);
  EXPECT_GE(high.y, area.top + padding - 1e-6);
  EXPECT_LE(low.y, area.bottom - padding + 1e-6);
  // The data is centred, and it touches the padding along its limiting direction.
  EXPECT_NEAR(0.5 * (low.x + high.x), 0.5 * (area.left + area.right), 1e-6);
  EXPECT_NEAR(0.5 * (low.y + high.y), 0.5 * (area.top + area.bottom), 1e-6);
  const bool fills_x = std::abs(high.x - low.x - (area.width() - 2 * padding)) < 1e-6;
  const bool fills_y = std::abs(low.y - high.y - (area.height() - 2 * padding)) < 1e-6;
  EXPECT_TRUE(fills_x || fills_y);
}

TEST(Viewport, EqualAspectForWideData) {
  expect_equal_aspect_and_inside(Box{-100, -1, 100, 1}, PixelRect{60, 40, 900, 800}, 20);
}

TEST(Viewport, EqualAspectForTallData) {
  expect_equal_aspect_and_inside(Box{3, -50, 4, 70}, PixelRect{60, 40, 900, 800}, 20);
}

TEST(Viewport, DegenerateDataGetsAFiniteScale) {
  const Viewport point =
      Viewport::fit_equal_aspect(Box{2, 3, 2, 3}, PixelRect{0, 0, 100, 100}, 0, 4.0);
  EXPECT_DOUBLE_EQ(point.scale_x(), 25.0);
  const Point centre = point.to_pixel({2, 3});
  EXPECT_DOUBLE_EQ(centre.x, 50.0);
  EXPECT_DOUBLE_EQ(centre.y, 50.0);
  const Viewport empty = Viewport::fit_equal_aspect(Box{}, PixelRect{0, 0, 100, 100}, 0);
  EXPECT_GT(empty.scale_x(), 0.0);
}

TEST(Viewport, IndependentScalesFillBothDirections) {
  const Viewport v = Viewport::fit_independent(Box{0, -1, 60, 1}, PixelRect{0, 0, 620, 220}, 10);
  EXPECT_NEAR(v.to_pixel({0, 1}).x, 10.0, 1e-9);
  EXPECT_NEAR(v.to_pixel({60, 1}).x, 610.0, 1e-9);
  EXPECT_NEAR(v.to_pixel({0, 1}).y, 10.0, 1e-9);
  EXPECT_NEAR(v.to_pixel({0, -1}).y, 210.0, 1e-9);
}

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_step(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_step(1.1), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(2.5), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(7.0), 10.0);
  EXPECT_DOUBLE_EQ(nice_step(0.3), 0.5);
  EXPECT_NEAR(nice_step(0.0012), 0.002, 1e-15);
  EXPECT_DOUBLE_EQ(nice_step(130.0), 200.0);
}

TEST(NiceTicks, TicksAreTheMultiplesInsideTheRange) {
  EXPECT_EQ(ticks_in(-1.2, 3.7, 1.0), (std::vector<double>{-1, 0, 1, 2, 3}));
  EXPECT_EQ(ticks_in(0.0, 10.0, 5.0), (std::vector<double>{0, 5, 10}));
  const std::vector<double> tenths = ticks_in(0.05, 0.35, 0.1);
  ASSERT_EQ(tenths.size(), 3u);
  EXPECT_NEAR(tenths[2], 0.3, 1e-12);
}

TEST(NiceTicks, LabelsUseTheStepsDecimalsAndARealMinus) {
  EXPECT_EQ(tick_label(2.5, 0.5), "2.5");
  EXPECT_EQ(tick_label(10, 5), "10");
  EXPECT_EQ(tick_label(-2, 1),
            "\xE2\x88\x92"
            "2");
  EXPECT_EQ(tick_label(-1e-17, 0.1), "0.0");  // no "-0.0"
  EXPECT_EQ(tick_label(0.002, 0.002), "0.002");
}

}  // namespace
}  // namespace swarmbox::render
