#include "render/tessellate.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace swarmbox::render {
namespace {

double area_of(const std::vector<float>& xy) {
  double area = 0.0;
  for (std::size_t k = 0; k + 5 < xy.size(); k += 6)
    area += 0.5 * std::abs((xy[k + 2] - xy[k]) * (xy[k + 5] - xy[k + 1]) -
                           (xy[k + 4] - xy[k]) * (xy[k + 3] - xy[k + 1]));
  return area;
}

TEST(Tessellate, StraightStrokeCoversLengthTimesWidth) {
  std::vector<float> xy;
  const std::vector<Point> line{{0, 0}, {30, 0}, {100, 0}};
  stroke_polyline(line, false, 4.0, std::nullopt, xy);
  EXPECT_NEAR(area_of(xy), 400.0, 1e-3);
}

TEST(Tessellate, DashesCoverTheirShareOfTheLine) {
  std::vector<float> xy;
  const std::vector<Point> line{{0, 0}, {37, 0}, {100, 0}};  // a vertex mid-dash
  stroke_polyline(line, false, 2.0, Dash{6.0, 4.0}, xy);
  EXPECT_NEAR(area_of(xy), 0.6 * 100 * 2.0, 1e-3);  // 10 whole periods, 60 % drawn
}

TEST(Tessellate, ConcavePolygonIsFilledExactlyOnce) {
  // An L: 3 x 3 square minus its 2 x 2 top-right corner = area 5.
  std::vector<float> xy;
  const std::vector<Point> l_shape{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  fill_polygon(l_shape, xy);
  EXPECT_NEAR(area_of(xy), 5.0, 1e-9);
  std::vector<float> reversed_xy;
  const std::vector<Point> reversed(l_shape.rbegin(), l_shape.rend());
  fill_polygon(reversed, reversed_xy);
  EXPECT_NEAR(area_of(reversed_xy), 5.0, 1e-9);
}

TEST(Tessellate, DiscApproachesItsArea) {
  std::vector<float> xy;
  fill_disc({10, 10}, 20.0, xy);
  EXPECT_NEAR(area_of(xy), std::numbers::pi * 400.0, 0.01 * std::numbers::pi * 400.0);
}

}  // namespace
}  // namespace swarmbox::render

#include "render/raster.hpp"

namespace swarmbox::render {
namespace {

TEST(Supersample, IsLoweredOnlyWhenTheBufferWouldBeTooLarge) {
  EXPECT_EQ(effective_supersample(1200, 900, 3), 3);
  EXPECT_EQ(effective_supersample(1200, 900, 1), 1);
  EXPECT_EQ(effective_supersample(3000, 2000, 3), 2);  // 9000 px would exceed the side limit
  EXPECT_EQ(effective_supersample(16000, 9000, 3), 1);
  EXPECT_EQ(effective_supersample(1200, 900, 0), 1);
  EXPECT_EQ(effective_supersample(10, 10, 40), 16);  // the box filter's 16-bit row sums
}

}  // namespace
}  // namespace swarmbox::render
