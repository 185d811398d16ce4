// Sweep plots (heatmap, mean + spread line) tested by their pixels and their draw lists.
#include "render/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include "render/font.hpp"
#include "render/png.hpp"
#include "sim/base/errors.hpp"
#include "test_pixels.hpp"

namespace swarmbox::render {
namespace {

namespace fs = std::filesystem;

bool has_label(const DrawList& list, const std::string& text) {
  for (const Label& label : list.labels)
    if (label.text == text) return true;
  return false;
}

/// controller.c in {4, 8, 16} x controller.u_d in {0.25, 0.5}; (16, 0.5) has no value.
HeatmapData three_by_two() {
  HeatmapData data;
  data.title = "test grid";
  data.x_label = "controller.c";
  data.y_label = "controller.u_d";
  data.value_label = "formation_error [m]";
  data.xs = {4, 8, 16};
  data.ys = {0.25, 0.5};
  // Row-major, y then x.
  data.values = {0.30, 0.20, 0.10,  // u_d = 0.25
                 0.90, 0.50, std::nullopt};
  data.missing_label = "no value (runs failed)";
  return data;
}

RenderOptions small() {
  RenderOptions options;
  options.width = 800;
  options.height = 600;
  return options;
}

class SweepPlot : public ::testing::Test {
 protected:
  void SetUp() override { ::unsetenv("DISPLAY"); }
  const Font font_{find_font("")};
};

TEST_F(SweepPlot, HeatmapHasTheRequestedSize) {
  const Image image = render_heatmap_image(three_by_two(), small());
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 600);
  EXPECT_EQ(image.rgb.size(), 800u * 600u * 3u);
}

TEST_F(SweepPlot, TheLargestMeanHasTheTopColourAndTheSmallestTheBottomColour) {
  const HeatmapData data = three_by_two();
  const DrawList list = build_heatmap(data, small(), font_);
  const Image image = render_heatmap_image(data, small());
  const Viewport& v = list.viewport;
  // Cell (i, j) (ranks of the swept values) is centred on world (i, j); sample a quarter of the
  // way to a corner so the value printed at the centre is not in the way.
  const Point largest = v.to_pixel({0.0 - 0.25, 1.0 + 0.25});   // 0.90 at (c = 4, u_d = 0.5)
  const Point smallest = v.to_pixel({2.0 - 0.25, 0.0 - 0.25});  // 0.10 at (16, 0.25)
  EXPECT_LE(distance(pixel_at(image, largest), viridis(1.0)), 6);
  EXPECT_LE(distance(pixel_at(image, smallest), viridis(0.0)), 6);
  // 0.50 at (8, 0.5) sits at (0.5 - 0.1) / 0.8 = half way up the map.
  EXPECT_LE(distance(pixel_at(image, v.to_pixel({1.0 - 0.25, 1.0 + 0.25})), viridis(0.5)), 6);
  // Equal cells although c = 4, 8, 16 is not evenly spaced.
  EXPECT_NEAR(v.to_pixel({1.5, 0}).x - v.to_pixel({0.5, 0}).x,
              v.to_pixel({2.5, 0}).x - v.to_pixel({1.5, 0}).x, 1e-9);
}

TEST_F(SweepPlot, AMissingCellIsHatchedGreyAndSaidInTheLegend) {
  const HeatmapData data = three_by_two();
  const DrawList list = build_heatmap(data, small(), font_);
  const Image image = render_heatmap_image(data, small());
  // The (16, 0.5) cell is cell (2, 1): every pixel well inside it is the missing fill, the
  // hatch colour or a blend of the two, and both colours occur.
  const Point a = list.viewport.to_pixel({1.6, 1.4});
  const Point b = list.viewport.to_pixel({2.4, 0.6});
  int fill = 0, hatch = 0;
  for (int y = static_cast<int>(a.y); y < static_cast<int>(b.y); ++y)
    for (int x = static_cast<int>(a.x); x < static_cast<int>(b.x); ++x) {
      const Colour c = image.at(x, y);
      ASSERT_EQ(c.r, c.g) << x << "," << y;  // grey, never a viridis colour
      ASSERT_EQ(c.g, c.b) << x << "," << y;
      ASSERT_GE(c.r, missing_style::kHatch.r - 2);
      ASSERT_LE(c.r, missing_style::kFill.r + 2);
      if (distance(c, missing_style::kFill) <= 3) ++fill;
      if (distance(c, missing_style::kHatch) <= 12) ++hatch;
    }
  EXPECT_GT(fill, 100);
  EXPECT_GT(hatch, 20);
  EXPECT_TRUE(has_label(list, "no value (runs failed)"));
}

TEST_F(SweepPlot, ACompleteGridHasNoMissingLegendEntry) {
  HeatmapData data = three_by_two();
  data.values.back() = 0.7;
  EXPECT_FALSE(has_label(build_heatmap(data, small(), font_), data.missing_label));
}

TEST_F(SweepPlot, AxisLabelsNameTheKeysAndTicksSitAtTheSweptValues) {
  const DrawList list = build_heatmap(three_by_two(), small(), font_);
  EXPECT_TRUE(has_label(list, "controller.c"));
  EXPECT_TRUE(has_label(list, "controller.u_d"));
  EXPECT_TRUE(has_label(list, "formation_error [m]"));  // the colour bar's title
  for (const char* tick : {"4", "8", "16", "0.25", "0.5"}) EXPECT_TRUE(has_label(list, tick));
  EXPECT_TRUE(has_label(list, "0.9"));  // a cell's printed value
}

TEST_F(SweepPlot, AGridWithoutAnyValueIsAllHatchedAndHasNoColourBar) {
  HeatmapData data = three_by_two();
  for (auto& value : data.values) value.reset();
  const DrawList list = build_heatmap(data, small(), font_);
  EXPECT_FALSE(has_label(list, data.value_label));
  EXPECT_TRUE(has_label(list, data.missing_label));
  const Image image = render_heatmap_image(data, small());
  const Colour centre = pixel_at(image, list.viewport.to_pixel({0.8, 0.2}));
  EXPECT_EQ(centre.r, centre.g);
  EXPECT_EQ(centre.g, centre.b);
}

TEST_F(SweepPlot, ValuesSpanningDecadesGetALogColourScale) {
  HeatmapData data = three_by_two();
  data.values = {1e-4, 1e-3, 1e-2, 1e-1, 1.0, std::nullopt};
  const ValueScale scale = heatmap_scale(data);
  EXPECT_TRUE(scale.log10);
  EXPECT_DOUBLE_EQ(scale.lo, 1e-4);
  EXPECT_DOUBLE_EQ(scale.hi, 1.0);
  EXPECT_NEAR(scale.fraction(1e-2), 0.5, 1e-12);
  data.scale = ValueAxis::linear;
  EXPECT_FALSE(heatmap_scale(data).log10);
  EXPECT_FALSE(heatmap_scale(three_by_two()).log10);  // 0.1 .. 0.9
}

TEST_F(SweepPlot, BadHeatmapInputIsAnInputError) {
  HeatmapData data = three_by_two();
  data.values.pop_back();
  EXPECT_THROW(build_heatmap(data, small(), font_), InputError);
  data = three_by_two();
  data.xs = {4, 8, 4};
  EXPECT_THROW(build_heatmap(data, small(), font_), InputError);
  data = three_by_two();
  data.ys = {};
  data.values = {};
  EXPECT_THROW(build_heatmap(data, small(), font_), InputError);
}

TEST_F(SweepPlot, HeatmapPngIsWrittenAndReadsBack) {
  const fs::path path =
      fs::temp_directory_path() / ("swarmbox_sweep_plot_" + std::to_string(::getpid()) + ".png");
  render_heatmap_png(three_by_two(), small(), path.string());
  const Image image = read_png(path.string());
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 600);
  fs::remove(path);
}

/// u_d in {0.25, 0.5, 0.75, 1.0}: mean 10, 20, -, 40 with a spread of +-4 (the third has none).
LineData four_points() {
  LineData data;
  data.title = "test line";
  data.x_label = "controller.u_d";
  data.y_label = "convergence_time [s]";
  data.points = {{0.25, 10.0, 6.0, 14.0},
                 {0.5, 20.0, 16.0, 24.0},
                 {0.75, std::nullopt, std::nullopt, std::nullopt},
                 {1.0, 40.0, 36.0, 44.0}};
  data.mean_label = "mean over 3 seeds";
  data.spread_label = "min\xE2\x80\x93max over 3 seeds";
  data.missing_label = "no value (never converged)";
  return data;
}

TEST_F(SweepPlot, LinePlotDrawsTheMeanTheSpreadBandAndHatchesAMissingPoint) {
  const LineData data = four_points();
  const DrawList list = build_line_plot(data, small(), font_);
  const Image image = render_line_plot_image(data, small());
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  const Viewport& v = list.viewport;
  const Colour mean_colour{0, 114, 178};
  // On the mean line half way between the first two points (the closest pixel of a 5 x 5 patch:
  // the line is under 2 px wide here).
  const Point on_line = v.to_pixel({0.375, 15.0});
  int closest = 1000;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      closest = std::min(closest,
                         distance(pixel_at(image, {on_line.x + dx, on_line.y + dy}), mean_colour));
  EXPECT_LE(closest, 30);
  // Inside the band (between mean and max), away from the line and the markers.
  const Colour band = pixel_at(image, v.to_pixel({0.375, 18.0}));
  EXPECT_LE(distance(band, mix(mean_colour, palette::kBackground, 0.75)), 6);
  // Above the band: background (or a grid line).
  const Colour above = pixel_at(image, v.to_pixel({0.375, 30.0}));
  EXPECT_GE(std::min({above.r, above.g, above.b}), palette::kGrid.r - 2);
  // The missing point's column is grey.
  const Colour column = pixel_at(image, v.to_pixel({0.75, 30.0}));
  EXPECT_EQ(column.r, column.g);
  EXPECT_EQ(column.g, column.b);
  EXPECT_LE(column.r, missing_style::kFill.r + 2);
  for (const char* text : {"controller.u_d", "convergence_time [s]", "mean over 3 seeds",
                           "min\xE2\x80\x93max over 3 seeds", "no value (never converged)"})
    EXPECT_TRUE(has_label(list, text)) << text;
}

TEST_F(SweepPlot, OneSeedGivesNoBandEntry) {
  LineData data = four_points();
  for (LinePoint& p : data.points) p.min = p.max = p.mean;
  EXPECT_FALSE(has_label(build_line_plot(data, small(), font_), data.spread_label));
}

TEST_F(SweepPlot, BadLineInputIsAnInputError) {
  LineData data = four_points();
  data.points[1].x = 0.25;
  EXPECT_THROW(build_line_plot(data, small(), font_), InputError);
  data.points.clear();
  EXPECT_THROW(build_line_plot(data, small(), font_), InputError);
}

}  // namespace
}  // namespace swarmbox::render
