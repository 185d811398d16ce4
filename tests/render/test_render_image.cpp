// Rendered pixels of a hand-made run: OSMesa with no DISPLAY, read back, tested pixel by pixel.
#include "render/render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "render/font.hpp"
#include "render/phase_plot.hpp"
#include "render/png.hpp"
#include "render/raster.hpp"
#include "render/render_error.hpp"
#include "render/time_series.hpp"
#include "sim/base/errors.hpp"
#include "test_pixels.hpp"
#include "test_recordings.hpp"

namespace swarmbox::render {
namespace {

namespace fs = std::filesystem;

class RenderImage : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("DISPLAY");  // headless: must not need an X server
    ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
    folder_ = fs::temp_directory_path() /
              ("swarmbox_render_test_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  const Recording recording_ = testing::three_robots_past_an_obstacle();
  const RenderScene scene_ = testing::scene_with_obstacles();
  fs::path folder_;
};

TEST(BoxFilter, EachPixelIsTheRoundedMeanOfItsSupersamples) {
  // A 4 x 3 px list at supersample 3, white, with a black rectangle over the left 1 1/3 px of
  // the top 2 px and a black bar over the top third of the bottom row: the supersamples whose
  // centres it covers are black (GL fills by pixel centre), so a pixel's value is
  // round(255 x white supersamples / 9). Checks the filter's rows (the buffer is read bottom row
  // first) and columns, and its rounding (255 x 6 / 9 = 170, 255 x 3 / 9 = 85, 255 x 2 / 9 = 56.7).
  DrawList list;
  list.width = 4;
  list.height = 3;
  list.background = {255, 255, 255};
  const Colour black{0, 0, 0};
  list.overlay.push_back(Polygon{{{0, 0}, {4.0 / 3.0, 0}, {4.0 / 3.0, 2}, {0, 2}}, black, {}});
  list.overlay.push_back(
      Polygon{{{0, 2}, {4, 2}, {4, 2 + 1.0 / 3.0}, {0, 2 + 1.0 / 3.0}}, black, {}});
  list.overlay.push_back(
      Polygon{{{3, 2}, {3 + 2.0 / 3.0, 2}, {3 + 2.0 / 3.0, 3}, {3, 3}}, black, {}});
  const Font font(find_font(""));
  const Image image = rasterize(list, font, 3);
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 3);
  const auto value = [&](int x, int y) {
    return static_cast<int>(image.rgb[(static_cast<std::size_t>(y) * 4 + x) * 3]);
  };
  for (int y = 0; y < 2; ++y) {
    EXPECT_EQ(value(0, y), 0) << y;    // covered
    EXPECT_EQ(value(1, y), 170) << y;  // its left third
    EXPECT_EQ(value(2, y), 255) << y;
    EXPECT_EQ(value(3, y), 255) << y;
  }
  EXPECT_EQ(value(0, 2), 170);  // the bar: its top third
  EXPECT_EQ(value(1, 2), 170);
  EXPECT_EQ(value(2, 2), 170);
  EXPECT_EQ(value(3, 2), 57);      // the bar and the left two thirds below it: 2 of 9 white
  for (int k = 0; k < 4 * 3; ++k)  // grey: the three channels alike
    EXPECT_TRUE(image.rgb[3 * k] == image.rgb[3 * k + 1] &&
                image.rgb[3 * k] == image.rgb[3 * k + 2]);
}

TEST(BoxFilter, EverySupersampleFactorAveragesItsBlocksLikeThePlainFormula) {
  // The filter is compiled separately for s = 1 to 4 and once for any other s. For each s, the
  // supersampled buffer is drawn on its own: the same triangles, s times larger, at s = 1 (each
  // vertex scaled by s, as the rasterizer scales them). Every output pixel must be round(sum /
  // s^2) of its s x s block of that buffer, channel by channel; s = 5 is the run-time instance.
  // (s = 1 is a copy: drawn the same way on both sides, it could not fail, so it is not here.)
  const Font font(find_font(""));
  const int width = 7, height = 5;
  const std::vector<std::array<Point, 3>> triangles = {
      {{{0.3, 0.2}, {6.1, 1.7}, {2.2, 4.9}}},
      {{{6.9, 0.1}, {4.4, 4.6}, {1.3, 3.1}}},
      {{{0.0, 5.0}, {7.0, 2.35}, {3.3, 0.45}}},
  };
  const std::vector<Colour> colours = {{200, 30, 10}, {15, 90, 240}, {40, 220, 120}};
  const auto draw = [&](int s_in_coordinates) {
    DrawList list;
    list.width = width * s_in_coordinates;
    list.height = height * s_in_coordinates;
    list.background = {250, 245, 235};
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      std::vector<Point> vertices;
      for (const Point& p : triangles[t])
        vertices.push_back({p.x * s_in_coordinates, p.y * s_in_coordinates});
      list.overlay.push_back(Polygon{vertices, colours[t], {}});
    }
    return list;
  };
  for (int s : {2, 3, 4, 5}) {
    const Image filtered = rasterize(draw(1), font, s);
    const Image buffer = rasterize(draw(s), font, 1);
    ASSERT_EQ(filtered.width, width);
    ASSERT_EQ(buffer.width, width * s);
    int mixed = 0;  // pixels whose block is not one colour: the averaging is really tested
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < 3; ++c) {
          int sum = 0, lowest = 255, highest = 0;
          for (int dy = 0; dy < s; ++dy)
            for (int dx = 0; dx < s; ++dx) {
              const int v = buffer.rgb[((static_cast<std::size_t>(y) * s + dy) * width * s +
                                        static_cast<std::size_t>(x) * s + dx) *
                                           3 +
                                       c];
              sum += v;
              lowest = std::min(lowest, v);
              highest = std::max(highest, v);
            }
          mixed += c == 0 && lowest != highest;
          const int expected = (sum + s * s / 2) / (s * s);
          ASSERT_EQ(filtered.rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c], expected)
              << "s " << s << " pixel " << x << ", " << y << " channel " << c;
        }
    EXPECT_GT(mixed, 3) << "s " << s;
  }
}

TEST_F(RenderImage, HasTheRequestedSize) {
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  options.crop_to_content = false;  // exactly this size (the crop is tested in test_stills)
  const Image image = render_trajectory_image(recording_, scene_, options);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 360);
  EXPECT_EQ(image.rgb.size(), 640u * 360u * 3u);
}

TEST_F(RenderImage, ObstacleMarkersRobotColoursAndBackgroundAreWhereTheyBelong) {
  RenderOptions options;  // 1200 x 900
  options.crop_to_content = false;
  const Font font(find_font(""));
  const DrawList list = build_phase_plot(recording_, scene_, options, font);
  const Image image = render_trajectory_image(recording_, scene_, options);
  ASSERT_EQ(image.width, 1200);
  ASSERT_EQ(image.height, 900);
  const Viewport& v = list.viewport;

  // The obstacles' centres are filled with the obstacle colour.
  EXPECT_LE(distance(pixel_at(image, v.to_pixel({0.0, 0.0})), palette::kObstacleFill), 3);
  EXPECT_LE(distance(pixel_at(image, v.to_pixel({4.0, -2.5})), palette::kObstacleFill), 3);

  // Each robot's start is ringed by its "o": the ring around the initial position is in the
  // robot's colour (not the background) almost all the way round.
  for (int i = 0; i < 3; ++i) {
    const RobotSample& start = recording_.at(0, i);
    const Point centre = v.to_pixel({start.x, start.y});
    const Colour colour = robot_colour(i, 3);
    int on_ring = 0;
    const int directions = 16;
    for (int d = 0; d < directions; ++d) {
      const double a = 2 * std::numbers::pi * d / directions;
      const Colour c =
          pixel_at(image, {centre.x + 5.5 * std::cos(a), centre.y + 5.5 * std::sin(a)});
      if (distance(c, colour) < distance(c, palette::kBackground)) ++on_ring;
    }
    EXPECT_GE(on_ring, 13) << "robot " << i;
    // Inside the "o", left of the start (the path leaves to the right), is background-ish.
    const Colour inside = pixel_at(image, {centre.x - 2.0, centre.y - 2.0});
    EXPECT_LT(distance(inside, palette::kBackground), distance(inside, colour)) << "robot " << i;
  }

  // Every robot's colour appears, and white background dominates.
  std::vector<int> seen(3, 0);
  long background = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Colour c = image.at(x, y);
      if (c == palette::kBackground) ++background;
      for (int i = 0; i < 3; ++i)
        if (distance(c, robot_colour(i, 3)) <= 30) ++seen[static_cast<std::size_t>(i)];
    }
  for (int i = 0; i < 3; ++i) EXPECT_GT(seen[static_cast<std::size_t>(i)], 200) << "robot " << i;
  EXPECT_GT(background, static_cast<long>(0.6 * image.width * image.height));

  // The avoidance stretch of robot 1 has its light halo next to the line.
  const Point over_obstacle = v.to_pixel({0.0, 3.0});
  bool halo = false;
  for (int dy = -6; dy <= 6; ++dy) {
    const Colour c = pixel_at(image, {over_obstacle.x, over_obstacle.y + dy});
    halo = halo || distance(c, mix(robot_colour(1, 3), palette::kBackground, 0.68)) <= 12;
  }
  EXPECT_TRUE(halo);
}

TEST_F(RenderImage, TwoRendersGiveIdenticalPixels) {
  const Image first = render_trajectory_image(recording_, scene_, {});
  const Image second = render_trajectory_image(recording_, scene_, {});
  EXPECT_TRUE(first.rgb == second.rgb);
}

TEST_F(RenderImage, TwoThreadsCanRenderAtOnce) {
  // Each render owns its OSMesa context, current on its own thread (sweep workers may render).
  const Image reference = render_trajectory_image(recording_, scene_, {});
  Image first, second;
  std::thread a([&] { first = render_trajectory_image(recording_, scene_, {}); });
  std::thread b([&] { second = render_trajectory_image(recording_, scene_, {}); });
  a.join();
  b.join();
  EXPECT_TRUE(first.rgb == reference.rgb);
  EXPECT_TRUE(second.rgb == reference.rgb);
}

TEST_F(RenderImage, PngHoldsTheRenderedPixelsAndNoTemporaryIsLeft) {
  const std::string path = (folder_ / "trajectory.png").string();
  render_trajectory_png(recording_, scene_, {}, path);
  const Image written = read_png(path);
  const Image rendered = render_trajectory_image(recording_, scene_, {});
  EXPECT_EQ(written.width, 1200);
  EXPECT_EQ(written.height, rendered.height);  // cropped to the content, at most 900
  EXPECT_TRUE(written.rgb == rendered.rgb);
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder_))
    files.push_back(entry.path().filename());
  EXPECT_EQ(files, std::vector<std::string>{"trajectory.png"});
}

TEST_F(RenderImage, AFailedWriteLeavesNoFileBehind) {
  EXPECT_THROW(
      render_trajectory_png(recording_, scene_, {}, (folder_ / "missing" / "t.png").string()),
      RenderError);
  fs::create_directory(folder_ / "taken.png");  // a folder where the PNG should go
  EXPECT_THROW(render_trajectory_png(recording_, scene_, {}, (folder_ / "taken.png").string()),
               RenderError);
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder_))
    files.push_back(entry.path().filename());
  EXPECT_EQ(files, std::vector<std::string>{"taken.png"});
}

TEST_F(RenderImage, AnImageLibpngRefusesIsAClearErrorAndNoFile) {
  // Wider than libpng's default limit of 1,000,000 px a row: libpng reports the error through
  // its callback (a longjmp back into the encoder), which must end as a RenderError naming the
  // file and libpng's reason, with nothing written.
  const Image wide(1'000'001, 1, {255, 255, 255});
  const std::string path = (folder_ / "wide.png").string();
  try {
    write_png(wide, path);
    FAIL() << "no error";
  } catch (const RenderError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("1000001 x 1 px: "), std::string::npos) << message;
    // libpng's reason is its warning ("Image width exceeds user limit in IHDR"), its error only
    // "Invalid IHDR data": the message must carry the warning.
    EXPECT_NE(message.find("width exceeds"), std::string::npos) << message;
  }
  EXPECT_TRUE(fs::is_empty(folder_));
  write_png(Image(3, 2, {1, 2, 3}), path);  // the encoder is usable after the error
  EXPECT_EQ(read_png(path).rgb, Image(3, 2, {1, 2, 3}).rgb);
}

TEST_F(RenderImage, AMissingFontIsAClearError) {
  RenderOptions options;
  options.font_path = "/nonexistent/font.ttf";
  try {
    render_trajectory_image(recording_, scene_, options);
    FAIL() << "no error for a missing font";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(standard_font_paths().empty());
}

TEST_F(RenderImage, TimeSeriesAreWrittenOrSkippedWithAReason) {
  const TimeSeriesFiles files = render_time_series_pngs(recording_, scene_, {}, folder_.string());
  EXPECT_EQ(files.written.size(), 2u);
  EXPECT_TRUE(files.skipped.empty());
  const Image errors = read_png((folder_ / "formation_error.png").string());
  EXPECT_EQ(errors.width, 1200);
  EXPECT_TRUE(fs::exists(folder_ / "headings.png"));

  Recording without_error = recording_;
  without_error.formation_error.clear();
  fs::remove(folder_ / "formation_error.png");
  const TimeSeriesFiles partial =
      render_time_series_pngs(without_error, scene_, {}, folder_.string());
  EXPECT_EQ(partial.written.size(), 1u);
  ASSERT_EQ(partial.skipped.size(), 1u);
  EXPECT_NE(partial.skipped[0].find("formation_error"), std::string::npos);
  EXPECT_FALSE(fs::exists(folder_ / "formation_error.png"));
}

TEST_F(RenderImage, ToleranceBandIsShadedBelowTheTolerance) {
  const Font font(find_font(""));
  const DrawList list = build_formation_error_plot(recording_, scene_, {}, font);
  const Image image = render_formation_error_image(recording_, scene_, {});
  // Under the tolerance (0.1 m) early on, where the error (2 exp(-t/2)) is far above it.
  int in_band = 0;
  for (double t : {0.7, 1.1, 1.3, 2.7})
    for (double e : {0.03, 0.05, 0.07}) {
      const Colour c = pixel_at(image, list.viewport.to_pixel({t, std::log10(e)}));
      if (distance(c, palette::kToleranceBand) <= 6) ++in_band;
    }
  EXPECT_GE(in_band, 9);
  const Colour above = pixel_at(image, list.viewport.to_pixel({8.0, std::log10(0.5)}));
  EXPECT_GT(distance(above, palette::kToleranceBand), 20);
}

}  // namespace
}  // namespace swarmbox::render
