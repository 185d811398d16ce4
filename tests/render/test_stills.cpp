// The stills' overlays, framing, large-swarm views and formats (issue 12): graph edges between
// known robot positions, --view and the crop to content, readable ids at 12 robots, the density
// map and heading bands above the robot threshold, log-axis ticks, and JPEG output.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "render/font.hpp"
#include "render/phase_plot.hpp"
#include "render/png.hpp"
#include "render/raster.hpp"
#include "render/render.hpp"
#include "render/time_series.hpp"
#include "sim/base/errors.hpp"
#include "test_pixels.hpp"
#include "test_recordings.hpp"

namespace swarmbox::render {
namespace {

namespace fs = std::filesystem;

/// How many of `count` points evenly along a -> b (world, ends excluded) are neither background
/// nor grid.
int inked_along(const Image& image, const Viewport& v, Point a, Point b, int count) {
  int inked = 0;
  for (int k = 1; k <= count; ++k) {
    const double f = static_cast<double>(k) / (count + 1);
    const Colour c = pixel_at(image, v.to_pixel({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)}));
    if (distance(c, palette::kBackground) > 40 && distance(c, palette::kGrid) > 40) ++inked;
  }
  return inked;
}

class Stills : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("DISPLAY");
    folder_ = fs::temp_directory_path() /
              ("swarmbox_stills_test_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  Image draw(const Recording& recording, const RenderScene& scene, const RenderOptions& options,
             DrawList* list_out = nullptr) {
    DrawList list = build_phase_plot(recording, scene, options, font_);
    Image image = rasterize(list, font_, options.supersample);
    if (list_out != nullptr) *list_out = std::move(list);
    return image;
  }

  const Recording recording_ = testing::three_robots_past_an_obstacle();
  const RenderScene scene_ = testing::scene_with_obstacles();
  const Font font_{find_font("")};
  fs::path folder_;
};

// ---------------------------------------------------------------- graph edges

TEST_F(Stills, GraphEdgesAreDrawnBetweenTheRobotsAtTheEndAndAtAChosenTime) {
  // Robots 0 and 1 end at (8, -5) and (8, ~0); at sample 40 (t = 2 s) they are at (-4.8, -5)
  // and (-4.8, 0.23). Nothing else crosses the middle of these segments.
  const int last = recording_.sample_count() - 1;
  RenderOptions options;
  options.crop_to_content = false;
  DrawList plain_list, edges_list;
  const Image plain = draw(recording_, scene_, options, &plain_list);
  RenderScene scene = scene_;
  scene.graph_name = "test pair";
  scene.graph.push_back({40, {{0, 1}}});
  scene.graph.push_back({last, {{0, 1}}});
  const Image edges = draw(recording_, scene, options, &edges_list);

  const auto end_of = [&](int sample, int robot) {
    const RobotSample& s = recording_.at(sample, robot);
    return Point{s.x, s.y};
  };
  const Viewport& v = edges_list.viewport;
  // The final edge is solid: inked all along its middle; without the edge, blank there.
  const Point a = end_of(last, 0), b = end_of(last, 1);
  const Point a_in{a.x, a.y + 0.25 * (b.y - a.y)}, b_in{a.x, a.y + 0.75 * (b.y - a.y)};
  EXPECT_EQ(inked_along(edges, v, a_in, b_in, 20), 20);
  EXPECT_EQ(inked_along(plain, plain_list.viewport, a_in, b_in, 20), 0);
  // The earlier one is dotted: inked over a good part of its middle, blank without it.
  const Point p = end_of(40, 0), q = end_of(40, 1);
  const Point p_in{p.x + 0.3 * (q.x - p.x), p.y + 0.3 * (q.y - p.y)};
  const Point q_in{p.x + 0.7 * (q.x - p.x), p.y + 0.7 * (q.y - p.y)};
  EXPECT_GE(inked_along(edges, v, p_in, q_in, 40), 12);
  EXPECT_EQ(inked_along(plain, plain_list.viewport, p_in, q_in, 40), 0);

  // The legend names both, and the earlier snapshot's time is written on the map.
  bool named_end = false, named_earlier = false, time_on_map = false;
  for (const Label& l : edges_list.labels) {
    named_end = named_end || l.text == "graph (test pair) at the end";
    named_earlier = named_earlier || l.text == "graph at t = 2 s";
    time_on_map = time_on_map || l.text == "t = 2 s";
  }
  EXPECT_TRUE(named_end);
  EXPECT_TRUE(named_earlier);
  EXPECT_TRUE(time_on_map);
}

TEST_F(Stills, TheFinalFormationIsOutlinedByItsHull) {
  // Move robot 1's last sample off the line x = 8, so the final positions span a triangle.
  Recording recording = recording_;
  const int last = recording.sample_count() - 1;
  recording.samples[static_cast<std::size_t>(last) * 3 + 1].x = 4.0;
  RenderOptions options;
  options.crop_to_content = false;
  DrawList list;
  const Image image = draw(recording, scene_, options, &list);
  // Inside the triangle (8,-5), (4,~0), (8,5), away from every path and body: the hull's tint.
  const Colour inside = pixel_at(image, list.viewport.to_pixel({7.0, -1.2}));
  EXPECT_NE(inside, palette::kBackground);
  EXPECT_LE(distance(inside, mix(palette::kNeutral, palette::kBackground, 0.93)), 6);
  bool named = false;
  for (const Label& l : list.labels) named = named || l.text == "final formation (hull)";
  EXPECT_TRUE(named);
}

// ---------------------------------------------------------------- framing

TEST_F(Stills, ViewShowsExactlyTheGivenBox) {
  RenderOptions options;
  options.view = Box{-8.0, -4.0, 8.0, 2.0};  // wide: the crop makes the picture short
  DrawList list;
  const Image image = draw(recording_, scene_, options, &list);
  const Box& world = list.viewport.world();
  const double tolerance = 0.01 * 16.0;  // a few px of rounding
  EXPECT_NEAR(world.x_min, -8.0, tolerance);
  EXPECT_NEAR(world.x_max, 8.0, tolerance);
  EXPECT_NEAR(world.y_min, -4.0, tolerance);
  EXPECT_NEAR(world.y_max, 2.0, tolerance);
  EXPECT_LT(image.height, 700);  // cropped to the wide view
  EXPECT_EQ(image.width, 1200);
  // The obstacle at the origin fills the middle of the view; the box obstacle (3.5..4.5 x
  // -3..-2) is cut at the view's right edge.
  EXPECT_LE(distance(pixel_at(image, list.viewport.to_pixel({0.0, 0.0})), palette::kObstacleFill),
            3);

  options.view = Box{1.0, 1.0, 1.0, 2.0};
  EXPECT_THROW(build_phase_plot(recording_, scene_, options, font_), InputError);
}

TEST_F(Stills, AWideArenaIsCroppedToItsContent) {
  // A 70 x 20 m arena: the uncropped 1200 x 900 frame would leave most of its height blank.
  RenderScene scene = scene_;
  scene.obstacles.push_back(
      {RenderObstacle::Kind::polygon, {}, 0.0, {{-35, -10}, {35, -10}, {35, -9.8}, {-35, -9.8}}});
  scene.obstacles.push_back(
      {RenderObstacle::Kind::polygon, {}, 0.0, {{-35, 9.8}, {35, 9.8}, {35, 10}, {-35, 10}}});
  RenderOptions options;
  DrawList cropped;
  const Image image = draw(recording_, scene, options, &cropped);
  EXPECT_EQ(image.width, 1200);
  EXPECT_EQ(image.height, cropped.height);
  EXPECT_LT(image.height, 600);
  // The content fills the plot: the world box is the arena's plus the padding, no more.
  const Box& world = cropped.viewport.world();
  EXPECT_LT(world.height(), 20.0 * 1.25);

  options.crop_to_content = false;
  const Image full = draw(recording_, scene, options);
  EXPECT_EQ(full.height, 900);
}

// ---------------------------------------------------------------- 12 robots

Recording twelve_robots() {
  Recording rec;
  rec.robot_count = 12;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.1 * k;
    rec.time.push_back(t);
    rec.formation_error.push_back(1.0);
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * std::numbers::pi * i / 12;
      const double r = 6.0 - 0.5 * t;
      rec.samples.push_back(
          {r * std::cos(a), r * std::sin(a), a, 0.5, 0.0, Mode::formation, 0.5, 0.0, 0.0});
    }
  }
  return rec;
}

TEST_F(Stills, TwelveRobotsHaveTwelveDistinctColoursLegendRowsAndIdLabels) {
  const Recording recording = twelve_robots();
  RenderScene scene = scene_;
  scene.obstacles.clear();
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < i; ++j)
      // The closest pair is Okabe-Ito's own orange / vermillion (82).
      EXPECT_GT(distance(robot_colour(i, 12), robot_colour(j, 12)), 75) << i << " vs " << j;
  RenderOptions options;
  DrawList list;
  const Image image = draw(recording, scene, options, &list);
  const PixelRect& plot = list.viewport.pixels();
  const auto is_id = [&plot](const Label& l) {  // a number inside the plot (not a tick label)
    return !l.text.empty() && l.text.find_first_not_of("0123456789") == std::string::npos &&
           l.at.x > plot.left && l.at.x < plot.right && l.at.y > plot.top && l.at.y < plot.bottom;
  };
  std::set<std::string> legend_rows, ids;
  for (const Label& l : list.labels) {
    if (l.text.rfind("robot ", 0) == 0) legend_rows.insert(l.text);
    if (is_id(l)) ids.insert(l.text);
  }
  EXPECT_EQ(legend_rows.size(), 12u);
  EXPECT_EQ(ids.size(), 12u);  // every robot's id next to its final body
  // Each id is written near its robot's final position, in (a darker shade of) its colour.
  const int last = recording.sample_count() - 1;
  for (const Label& l : list.labels) {
    if (!is_id(l)) continue;
    const int id = std::stoi(l.text);
    const RobotSample& s = recording.at(last, id);
    const Point p = list.viewport.to_pixel({s.x, s.y});
    EXPECT_LT(std::hypot(l.at.x - p.x, l.at.y - p.y), 60.0) << "id " << id;
    EXPECT_EQ(l.colour, mix(robot_colour(id, 12), Colour{0, 0, 0}, 0.3));
  }
  (void)image;
}

// ---------------------------------------------------------------- large swarms

TEST_F(Stills, AboveTheThresholdTheMapIsADensityOfTimeSpent) {
  RenderOptions options;
  options.crop_to_content = false;
  options.density_threshold = 2;  // the three robots count as a large swarm
  DrawList list;
  const Image image = draw(recording_, scene_, options, &list);
  // No robot paths any more: no polyline in a robot colour.
  int robot_lines = 0;
  for (const Shape& shape : list.data)
    if (const auto* l = std::get_if<Polyline>(&shape))
      for (int i = 0; i < 3; ++i) robot_lines += l->stroke.colour == robot_colour(i, 3);
  EXPECT_EQ(robot_lines, 0);
  // Robot 0's lane (y = -5) is coloured along viridis; the empty space between lanes is not.
  const auto near_viridis = [](Colour c) {
    int best = 1000;
    for (int k = 0; k <= 100; ++k) best = std::min(best, distance(c, viridis(k / 100.0)));
    return best;
  };
  const Colour lane = pixel_at(image, list.viewport.to_pixel({-6.0, -5.0}));
  EXPECT_LE(near_viridis(lane), 12) << int(lane.r) << "," << int(lane.g) << "," << int(lane.b);
  EXPECT_GT(distance(lane, palette::kBackground), 100);
  const Colour gap = pixel_at(image, list.viewport.to_pixel({-6.3, -2.6}));
  EXPECT_LE(std::min(distance(gap, palette::kBackground), distance(gap, palette::kGrid)), 6);
  bool titled = false;
  for (const Label& l : list.labels) titled = titled || l.text.rfind("time spent", 0) == 0;
  EXPECT_TRUE(titled);
}

TEST_F(Stills, AboveTheThresholdHeadingsAreAMedianAndBands) {
  RenderOptions options;
  options.density_threshold = 2;
  const DrawList list = build_headings_plot(recording_, scene_, options, font_);
  int robot_lines = 0, band_quads = 0;
  for (const Shape& shape : list.data) {
    // (Robot 0's blue is also the median's: only robots 1 and 2 tell.)
    if (const auto* l = std::get_if<Polyline>(&shape))
      for (int i = 1; i < 3; ++i) robot_lines += l->stroke.colour == robot_colour(i, 3);
    if (std::holds_alternative<Polygon>(shape)) ++band_quads;
  }
  EXPECT_EQ(robot_lines, 0);
  EXPECT_GE(band_quads, 2 * (recording_.sample_count() - 1));  // two bands, a quad per interval
  std::set<std::string> legend;
  for (const Label& l : list.labels) legend.insert(l.text);
  EXPECT_TRUE(legend.count("median (about the mean heading)"));
  EXPECT_TRUE(legend.count("middle 50 % of robots"));
  EXPECT_TRUE(legend.count("middle 90 % of robots"));

  // The median of three headings is the middle robot's: at t = 3.5 s robot 1 climbs (its
  // heading > 0) while robots 0 and 2 drive straight (0), so the median is 0 and the band's top
  // is above it. Pixel check: the median line's colour sits at heading 0 there.
  const Image image = rasterize(list, font_, options.supersample);
  const Colour at_zero = pixel_at(image, list.viewport.to_pixel({3.5, 0.0}));
  EXPECT_LE(distance(at_zero, Colour{0, 114, 178}), 40);
}

// ---------------------------------------------------------------- log axis

/// Numeric tick labels left of the plot (the y axis) of a formation-error plot over [lo, hi].
int y_tick_labels(double lo, double hi, const Font& font) {
  Recording rec = testing::three_robots_past_an_obstacle();
  for (std::size_t k = 0; k < rec.formation_error.size(); ++k)
    rec.formation_error[k] = hi * std::pow(lo / hi, static_cast<double>(k) / (rec.time.size() - 1));
  RenderScene scene = testing::scene_with_obstacles();
  scene.tolerance.reset();
  const DrawList list = build_formation_error_plot(rec, scene, RenderOptions{}, font);
  int count = 0;
  for (const Label& l : list.labels)
    if (l.at.x < list.viewport.pixels().left && !l.vertical && !l.text.empty() &&
        l.text.find_first_not_of("0123456789.\xE2\x88\x92") == std::string::npos)
      ++count;
  return count;
}

TEST_F(Stills, ALogAxisAlwaysHasAtLeastTwoTickLabels) {
  EXPECT_GE(y_tick_labels(0.31, 0.47, font_), 2);  // inside one 1-2-5 step
  EXPECT_GE(y_tick_labels(0.21, 0.29, font_), 2);  // inside one 1..9 step
  EXPECT_GE(y_tick_labels(3.0, 9.0, font_), 2);
  EXPECT_GE(y_tick_labels(0.06, 0.9, font_), 2);  // > 1 decade, one power of ten
  EXPECT_GE(y_tick_labels(1.001, 1.002, font_), 2);
}

// ---------------------------------------------------------------- formats

TEST_F(Stills, AJpgNameWritesARealJpeg) {
  RenderOptions options;
  options.crop_to_content = false;
  const fs::path path = folder_ / "map.jpg";
  render_trajectory_png(recording_, scene_, options, path.string());
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[3] = {0, 0, 0};
  in.read(reinterpret_cast<char*>(magic), 3);
  EXPECT_EQ(magic[0], 0xFF);  // SOI + a marker: JPEG, not PNG bytes under a .jpg name
  EXPECT_EQ(magic[1], 0xD8);
  EXPECT_EQ(magic[2], 0xFF);
  const Image decoded = read_png(path.string());  // stb_image decodes JPEG too
  EXPECT_EQ(decoded.width, 1200);
  EXPECT_EQ(decoded.height, 900);
  DrawList list;
  draw(recording_, scene_, options, &list);
  EXPECT_LE(distance(pixel_at(decoded, list.viewport.to_pixel({0.0, 0.0})), palette::kObstacleFill),
            15);
  EXPECT_EQ(image_format_of("A.JPEG"), ImageFormat::jpeg);
  EXPECT_EQ(image_format_of("a.Png"), ImageFormat::png);
}

TEST_F(Stills, AnUnknownExtensionIsRefusedBeforeAnythingIsWritten) {
  for (const char* name : {"map.bmp", "map", "map.png.txt"}) {
    const fs::path path = folder_ / name;
    try {
      render_trajectory_png(recording_, scene_, RenderOptions{}, path.string());
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(".png or .jpg"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path)) << name;
  }
}

// ---------------------------------------------------------------- progress

TEST_F(Stills, ProgressRisesToOne) {
  std::vector<double> seen;
  RenderOptions options;
  options.progress = [&seen](double f) { seen.push_back(f); };
  render_trajectory_png(recording_, scene_, options, (folder_ / "p.png").string());
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_GE(seen[k], seen[k - 1]);
}

}  // namespace
}  // namespace swarmbox::render
