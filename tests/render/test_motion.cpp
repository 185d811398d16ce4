// The moving views' pure parts: frame planning, graph edges, one video frame's draw list, the
// GIF palette, base64 and the replay page's embedded data.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include <unistd.h>

#include <gtest/gtest.h>

#include "render/font.hpp"
#include "render/motion.hpp"
#include "render/palette.hpp"
#include "render/raster.hpp"
#include "render/replay_html.hpp"
#include "render/video.hpp"
#include "render/video_frame.hpp"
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

Recording uniform_recording(double duration, double every, int robots = 2) {
  Recording rec;
  rec.robot_count = robots;
  const int samples = static_cast<int>(std::lround(duration / every)) + 1;
  for (int k = 0; k < samples; ++k) {
    rec.time.push_back(k * every);
    for (int i = 0; i < robots; ++i)
      rec.samples.push_back(
          {k * every, static_cast<double>(i), 0.0, 1.0, 0.0, Mode::formation, 1.0, 0.0, 0.0});
  }
  return rec;
}

TEST(FramePlan, DefaultShowsTheWholeRunInAtMostTwentySeconds) {
  const Recording rec = uniform_recording(160.0, 0.05);
  EXPECT_DOUBLE_EQ(default_speed(rec), 8.0);
  const FramePlan plan = plan_frames(rec, 25.0, 0.0);
  EXPECT_DOUBLE_EQ(plan.speed, 8.0);
  ASSERT_EQ(plan.samples.size(), 501u);  // 20 s at 25 fps, plus the first frame
  EXPECT_NEAR(plan.seconds(), 20.04, 1e-9);
  EXPECT_EQ(plan.samples.front(), 0);
  EXPECT_EQ(plan.samples.back(), rec.sample_count() - 1);
  EXPECT_TRUE(std::is_sorted(plan.samples.begin(), plan.samples.end()));
  // Frame k shows t = 0.32 k: sample 6.4 k, rounded down.
  EXPECT_EQ(plan.samples[1], 6);
  EXPECT_EQ(plan.samples[5], 32);
}

TEST(FramePlan, ShortRunsPlayInRealTimeAndTheLastSampleIsAlwaysShown) {
  const Recording rec = uniform_recording(10.0, 0.1);
  EXPECT_DOUBLE_EQ(default_speed(rec), 1.0);
  const FramePlan plan = plan_frames(rec, 10.0, 0.0);
  EXPECT_EQ(plan.samples.size(), 101u);
  const FramePlan odd = plan_frames(rec, 10.0, 3.0);  // 0.3 s per frame: 0 .. 9.9, then 10
  EXPECT_EQ(odd.samples.size(), 35u);
  EXPECT_EQ(odd.samples[33], 99);
  EXPECT_EQ(odd.samples.back(), 100);
}

TEST(FramePlan, RejectsBadRates) {
  const Recording rec = uniform_recording(1.0, 0.1);
  EXPECT_THROW(plan_frames(rec, 0.0, 1.0), InputError);
  EXPECT_THROW(plan_frames(rec, 500.0, 1.0), InputError);
  EXPECT_THROW(plan_frames(Recording{}, 25.0, 1.0), InputError);
}

TEST(GraphEdges, EachPairOnceSmallerIdFirst) {
  const std::vector<GraphEdge> ring = undirected_edges({{1}, {2}, {3}, {0}});
  EXPECT_EQ(ring, (std::vector<GraphEdge>{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  const std::vector<GraphEdge> both = undirected_edges({{1, 2}, {0}, {0, 2}});
  EXPECT_EQ(both, (std::vector<GraphEdge>{{0, 1}, {0, 2}}));  // self-loop dropped
}

template <class T>
std::vector<const T*> shapes_of(const std::vector<Shape>& shapes) {
  std::vector<const T*> out;
  for (const Shape& s : shapes)
    if (const T* t = std::get_if<T>(&s)) out.push_back(t);
  return out;
}

MotionScene motion_of(const RenderScene& scene, std::vector<GraphEdge> edges) {
  MotionScene motion;
  motion.scene = scene;
  motion.graph_name = "test";
  motion.edges_at = [edges](int, std::vector<GraphEdge>& out) {
    out.insert(out.end(), edges.begin(), edges.end());
  };
  return motion;
}

TEST(MotionFrames, AFrameShowsRobotsEdgesModeTrailAndTime) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  const MotionScene motion = motion_of(testing::scene_with_obstacles(), {{0, 1}, {1, 2}});
  FixedWidthText text;
  MotionFrameOptions options;
  options.trail_seconds = 4.0;
  options.speed = 2.0;
  MotionFrames frames(rec, motion, options, text);
  const int sample = 100;  // t = 5 s, x = 0: robot 1 is over the obstacle, avoiding
  ASSERT_EQ(rec.at(sample, 1).mode, Mode::avoid);
  const DrawList list = frames.frame(sample);

  // Graph edges: straight lines between the robots' positions at this sample.
  int edges = 0;
  for (const Polyline* line : shapes_of<Polyline>(list.data))
    if (line->points.size() == 2 && std::abs(line->points[0].x - rec.at(sample, 0).x) < 1e-12 &&
        std::abs(line->points[0].y - rec.at(sample, 0).y) < 1e-12 &&
        std::abs(line->points[1].y - rec.at(sample, 1).y) < 1e-12)
      ++edges;
  EXPECT_EQ(edges, 1);

  // Avoidance: exactly one dashed ring, around robot 1.
  int rings = 0;
  for (const Circle* c : shapes_of<Circle>(list.data))
    if (c->outline && c->outline->dash) {
      ++rings;
      EXPECT_NEAR(c->centre.x, rec.at(sample, 1).x, 1e-12);
      EXPECT_NEAR(c->centre.y, rec.at(sample, 1).y, 1e-12);
    }
  EXPECT_EQ(rings, 1);

  // Bodies: a disc (robot_radius, never under 6 px) at each robot.
  int bodies = 0;
  for (const Circle* c : shapes_of<Circle>(list.data))
    if (c->fill && !c->radius_in_pixels && c->radius < 1.0) ++bodies;
  EXPECT_EQ(bodies, 3);

  // Trails: the newest piece in the robot's own colour, older ones fade towards white, none
  // older than the trail (4 s: x from -1.6 * 4 = -6.4 m behind).
  const Colour blue = robot_colour(0, 3);
  bool newest = false, faded = false;
  for (const Polyline* line : shapes_of<Polyline>(list.data)) {
    if (line->points.size() < 2 || line->stroke.dash) continue;
    for (Point p : line->points) {
      if (std::abs(p.y + 5.0) < 1e-9) {
        EXPECT_GE(p.x, rec.at(sample, 0).x - 6.4 - 1e-9);
      }
    }
    if (std::abs(line->points.back().y + 5.0) > 1e-9) continue;
    if (line->stroke.colour == blue) newest = true;
    if (line->stroke.colour.b > blue.b && line->stroke.colour.r > blue.r) faded = true;
  }
  EXPECT_TRUE(newest);
  EXPECT_TRUE(faded);

  // Time stamp and ids.
  const auto has_label = [&](const std::string& prefix) {
    return std::any_of(list.labels.begin(), list.labels.end(),
                       [&](const Label& l) { return l.text.rfind(prefix, 0) == 0; });
  };
  EXPECT_TRUE(has_label("t = 5.0 s / 10.0 s"));
  EXPECT_TRUE(has_label("1"));
  EXPECT_TRUE(has_label("graph: test"));
  EXPECT_TRUE(has_label("avoidance mode"));
}

TEST(MotionFrames, TheFrameStaysFixedAndTimeVaryingEdgesAreAskedEachFrame) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  MotionScene motion = motion_of(testing::scene_with_obstacles(), {{0, 2}});
  int asked = 0;
  motion.edges_at = [&asked](int sample, std::vector<GraphEdge>& out) {
    ++asked;
    if (sample > 50) out.push_back({0, 1});
  };
  motion.edges_time_varying = true;
  FixedWidthText text;
  MotionFrames frames(rec, motion, {}, text);
  const DrawList a = frames.frame(10), b = frames.frame(190);
  EXPECT_EQ(asked, 2);
  EXPECT_EQ(a.viewport.world().x_min, b.viewport.world().x_min);
  EXPECT_EQ(a.viewport.world().y_max, b.viewport.world().y_max);
  motion.edges_time_varying = false;
  asked = 0;
  MotionFrames fixed(rec, motion, {}, text);
  fixed.frame(10);
  fixed.frame(190);
  EXPECT_EQ(asked, 1);  // a static graph is asked once
}

TEST(MotionFrames, AFollowingViewMovesWithTheGroupAndKeepsItInView) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  const MotionScene motion = motion_of(testing::scene_with_obstacles(), {});
  FixedWidthText text;
  MotionFrameOptions options;
  options.follow = true;
  options.trail_seconds = 2.0;
  MotionFrames frames(rec, motion, options, text);
  const DrawList early = frames.frame(10), late = frames.frame(190);
  EXPECT_LT(early.viewport.world().x_max, late.viewport.world().x_min + 8.0);
  EXPECT_GT(late.viewport.world().x_min, early.viewport.world().x_min + 10.0);
  for (int sample : {10, 100, 190}) {
    const Box world = frames.frame(sample).viewport.world();
    for (int i = 0; i < rec.robot_count; ++i)
      EXPECT_TRUE(world.contains({rec.at(sample, i).x, rec.at(sample, i).y}))
          << "robot " << i << " at sample " << sample;
  }
}

TEST(MotionFrames, DefaultTrailIsAFifthOfTheRun) {
  EXPECT_DOUBLE_EQ(default_trail_seconds(160.0), 32.0);
  EXPECT_DOUBLE_EQ(default_trail_seconds(5.0), 2.0);
}

TEST(Rasterizer, ReusingTheContextGivesTheSamePixels) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  const MotionScene motion = motion_of(testing::scene_with_obstacles(), {{0, 1}});
  const Font font(find_font(""));
  MotionFrameOptions options;
  options.width = 400;
  options.height = 300;
  MotionFrames frames(rec, motion, options, font);
  Rasterizer reused;
  const Image first = reused(frames.frame(20), font, 2);
  const Image second = reused(frames.frame(180), font, 2);
  EXPECT_NE(first.rgb, second.rgb);
  EXPECT_EQ(second.rgb, rasterize(frames.frame(180), font, 2).rgb);
  EXPECT_EQ(first.rgb, rasterize(frames.frame(20), font, 2).rgb);
}

TEST(Palette, KeepsFlatColoursExactlyAndMapsToTheNearest) {
  Image image(64, 64, palette::kBackground);
  const Colour blue = robot_colour(0, 4), text = palette::kText;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (y < 8) image.blend(x, y, blue, 255);
      if (y >= 8 && y < 12) image.blend(x, y, text, 255);
      if (y >= 20) image.blend(x, y, Colour{static_cast<std::uint8_t>(4 * x), 0, 0}, 255 - 4 * y);
    }
  Palette palette = Palette::for_images({&image, 1}, 16);
  ASSERT_LE(palette.colours().size(), 16u);
  for (Colour c : {palette::kBackground, blue, text})
    EXPECT_EQ(palette.colours()[palette.index_of(c)], c);
  // Any colour maps to an entry at the least distance (checked against every entry).
  const auto distance = [](Colour a, Colour b) {
    const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
    return dr * dr + dg * dg + db * db;
  };
  for (Colour c :
       {Colour{250, 250, 252}, Colour{0, 120, 170}, Colour{128, 3, 3}, Colour{9, 9, 9}}) {
    const int got = distance(c, palette.colours()[palette.index_of(c)]);
    for (Colour entry : palette.colours()) EXPECT_LE(got, distance(c, entry));
  }
  std::vector<std::uint8_t> indices;
  palette.map(image, indices);
  ASSERT_EQ(indices.size(), 64u * 64u);
  EXPECT_EQ(palette.colours()[indices[0]], blue);
  // Deterministic: the same frames give the same table.
  EXPECT_EQ(Palette::for_images({&image, 1}, 16).colours(), palette.colours());
}

TEST(Palette, FewColoursAreKeptAsTheyAre) {
  Image image(4, 1, palette::kBackground);
  image.blend(1, 0, Colour{1, 2, 3}, 255);
  const Palette palette = Palette::for_images({&image, 1}, 255);
  EXPECT_EQ(palette.colours().size(), 2u);
}

TEST(Base64, Rfc4648Vectors) {
  const auto b64 = [](const char* s) { return base64(s, std::strlen(s)); };
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

std::vector<unsigned char> unbase64(const std::string& text) {
  std::vector<unsigned char> out;
  int bits = 0, value = 0;
  for (char c : text) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(alphabet, c);
    if (c == '=' || at == nullptr) break;
    value = (value << 6) | static_cast<int>(at - alphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((value >> bits) & 0xff));
    }
  }
  return out;
}

/// The base64 text of `"key":"..."` in the page's data.
std::string field(const std::string& html, const std::string& key) {
  const std::string open = "\"" + key + "\":\"";
  const std::size_t at = html.find(open);
  if (at == std::string::npos) return "";
  const std::size_t from = at + open.size();
  return html.substr(from, html.find('"', from) - from);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ReplayHtml, EmbedsEveryFrameOfAShortRunAsFloat32) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  RenderScene scene = testing::scene_with_obstacles();
  scene.title = "evil </script><script>alert(1)</script>";
  const MotionScene motion = motion_of(scene, {{0, 1}});
  ReplayReport report;
  const std::string html = replay_html(rec, motion, {}, &report);
  EXPECT_EQ(report.frames, 201);
  EXPECT_EQ(report.stride, 1);
  EXPECT_EQ(count(html, "</script>"), 1u);  // the title cannot close the page's script
  EXPECT_NE(html.find("\\u003c/script>"), std::string::npos);
  EXPECT_EQ(html.find("/*SWARMBOX_DATA*/"), std::string::npos);
  EXPECT_EQ(count(html, "http"), 0u);  // nothing to fetch
  const std::vector<unsigned char> x = unbase64(field(html, "x"));
  ASSERT_EQ(x.size(), 201u * 3u * sizeof(float));
  float last_x = 0.0f;
  std::memcpy(&last_x, x.data() + (200 * 3 + 1) * sizeof(float), sizeof(float));
  EXPECT_FLOAT_EQ(last_x, static_cast<float>(rec.at(200, 1).x));
  const std::vector<unsigned char> mode = unbase64(field(html, "mode"));
  ASSERT_EQ(mode.size(), 201u * 3u);
  EXPECT_EQ(mode[100 * 3 + 1], 1);  // robot 1 avoids at t = 5 s
  EXPECT_EQ(mode[100 * 3 + 0], 0);
  EXPECT_EQ(unbase64(field(html, "pairs")), (std::vector<unsigned char>{0, 0, 1, 0}));
}

TEST(ReplayHtml, LongRunsAreDecimatedAndSaySo) {
  const Recording rec = uniform_recording(100.0, 0.01, 10);  // 10,001 samples x 10 robots
  ReplayOptions options;
  options.max_robot_samples = 20'000;  // 2000 frames of 10 robots
  ReplayReport report;
  const std::string html = replay_html(rec, motion_of({}, {}), options, &report);
  EXPECT_EQ(report.stride, 6);
  EXPECT_EQ(report.frames, 1668);  // 0, 6, ..., 9996, then the last sample
  EXPECT_NE(html.find("\"stride\":6"), std::string::npos);
  const std::vector<unsigned char> time = unbase64(field(html, "time"));
  ASSERT_EQ(time.size(), 1668u * sizeof(float));
  float last = 0.0f;
  std::memcpy(&last, time.data() + time.size() - sizeof(float), sizeof(float));
  EXPECT_FLOAT_EQ(last, 100.0f);
}

TEST(ReplayHtml, TimeVaryingEdgesArePerFrame) {
  const Recording rec = testing::three_robots_past_an_obstacle();
  MotionScene motion = motion_of({}, {});
  motion.edges_time_varying = true;
  motion.edges_at = [](int sample, std::vector<GraphEdge>& out) {
    out.push_back({0, 1});
    if (sample >= 100) out.push_back({1, 2});
  };
  const std::string html = replay_html(rec, motion, {});
  const std::vector<unsigned char> offsets = unbase64(field(html, "offsets"));
  ASSERT_EQ(offsets.size(), 202u * 4u);
  std::uint32_t total = 0;
  std::memcpy(&total, offsets.data() + offsets.size() - 4, 4);
  EXPECT_EQ(total, 100u * 1u + 101u * 2u);
}

TEST(VideoFormat, FromTheExtension) {
  EXPECT_EQ(video_format_of("a/b.mp4"), VideoFormat::mp4);
  EXPECT_EQ(video_format_of("B.GIF"), VideoFormat::gif);
  EXPECT_THROW(video_format_of("x.avi"), InputError);
  EXPECT_THROW(video_format_of("x"), InputError);
}

}  // namespace
}  // namespace swarmbox::render
