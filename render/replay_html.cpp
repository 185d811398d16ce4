#include "render/replay_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <vector>

#include "render/colour.hpp"
#include "render/phase_plot.hpp"
#include "render/render_error.hpp"
#include "render/video_frame.hpp"
#include "sim/base/atomic_file.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/json.hpp"

namespace swarmbox::render {

namespace {

// The page template, with the marker where the data goes (generated from replay_page.html).
#include "render/replay_page.inc"

constexpr std::string_view kDataMarker = "/*SWARMBOX_DATA*/null";

template <class T>
std::string base64_of(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

std::string hex(Colour c) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text = "#";
  for (std::uint8_t v : {c.r, c.g, c.b}) {
    text += kDigits[v >> 4];
    text += kDigits[v & 15];
  }
  return text;
}

std::string point_list(const std::vector<Point>& points) {
  std::string out = "[";
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0) out += ',';
    out += '[';
    out += json::number(points[k].x);
    out += ',';
    out += json::number(points[k].y);
    out += ']';
  }
  out += ']';
  return out;
}

/// `"key":"<base64>"` for a JSON object (with a leading comma).
template <class T>
void add_array(std::string& out, const char* key, const std::vector<T>& values) {
  out += ",\"";
  out += key;
  out += "\":\"";
  out += base64_of(values);
  out += '"';
}

/// `"key":value` (with a leading comma).
void add_field(std::string& out, const char* key, const std::string& value) {
  out += ",\"";
  out += key;
  out += "\":";
  out += value;
}

/// "0" / "-1.5" etc. for JSON keys that must be numbers even when not finite.
std::string num(double v) {
  return std::isfinite(v) ? json::number(v) : "0";
}

float wrapped(double theta) {
  const double two_pi = 2 * std::numbers::pi;
  return static_cast<float>(theta - two_pi * std::floor((theta + std::numbers::pi) / two_pi));
}

}  // namespace

std::string base64(const void* bytes, std::size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* in = static_cast<const unsigned char*>(bytes);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 2 < size; k += 3) {
    const unsigned v = (in[k] << 16) | (in[k + 1] << 8) | in[k + 2];
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (k < size) {
    const unsigned v = (in[k] << 16) | (k + 1 < size ? in[k + 1] << 8 : 0);
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += k + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string replay_html(const Recording& recording, const MotionScene& motion,
                        const ReplayOptions& options, ReplayReport* report) {
  check_recording(recording);
  const int n = recording.robot_count;
  const int samples = recording.sample_count();
  // Decimation: every stride-th sample, always ending on the last one.
  const std::size_t per_robot_budget =
      std::max<std::size_t>(2, options.max_robot_samples / static_cast<std::size_t>(n));
  const std::size_t frame_budget = std::min<std::size_t>(
      per_robot_budget, static_cast<std::size_t>(std::max(2, options.max_frames)));
  const int stride = static_cast<int>(std::max<std::size_t>(
      1, (static_cast<std::size_t>(samples) + frame_budget - 1) / frame_budget));
  std::vector<int> kept;
  for (int k = 0; k < samples; k += stride) kept.push_back(k);
  if (kept.back() != samples - 1) kept.push_back(samples - 1);
  const std::size_t frames = kept.size();

  std::vector<float> time, x, y, theta, u, omega, u_cmd, omega_cmd;
  std::vector<std::uint8_t> mode;
  const std::size_t cells = frames * static_cast<std::size_t>(n);
  for (auto* v : {&x, &y, &theta, &u, &omega, &u_cmd, &omega_cmd}) v->reserve(cells);
  mode.reserve(cells);
  for (int k : kept) {
    time.push_back(static_cast<float>(recording.time[static_cast<std::size_t>(k)]));
    for (int i = 0; i < n; ++i) {
      const RobotSample& s = recording.at(k, i);
      x.push_back(static_cast<float>(s.x));
      y.push_back(static_cast<float>(s.y));
      theta.push_back(wrapped(s.theta));
      u.push_back(static_cast<float>(s.u));
      omega.push_back(static_cast<float>(s.omega));
      u_cmd.push_back(static_cast<float>(s.u_cmd));
      omega_cmd.push_back(static_cast<float>(s.omega_cmd));
      mode.push_back(static_cast<std::uint8_t>(s.mode));
    }
  }

  // Graph: one edge list for a static graph, else per frame (offsets into one pair list).
  std::string graph = "null";
  int edge_stride = 1;
  if (motion.edges_at) {
    std::vector<GraphEdge> edges;
    const bool wide = n > 65535;
    std::vector<std::uint16_t> pairs16;
    std::vector<std::uint32_t> pairs32, offsets{0};
    const auto push = [&](const GraphEdge& e) {
      if (wide) {
        pairs32.push_back(static_cast<std::uint32_t>(e.a));
        pairs32.push_back(static_cast<std::uint32_t>(e.b));
      } else {
        pairs16.push_back(static_cast<std::uint16_t>(e.a));
        pairs16.push_back(static_cast<std::uint16_t>(e.b));
      }
    };
    if (!motion.edges_time_varying) {
      motion.edges_at(kept.front(), edges);
      for (const GraphEdge& e : edges) push(e);
      offsets.push_back(static_cast<std::uint32_t>(edges.size()));
    } else {
      // Estimate from the first frame how many frames can carry their edges.
      motion.edges_at(kept.front(), edges);
      const std::size_t per_frame = std::max<std::size_t>(1, edges.size());
      const std::size_t total = per_frame * frames;
      edge_stride = static_cast<int>(
          std::max<std::size_t>(1, (total + options.max_edges - 1) / options.max_edges));
      edges.clear();
      for (std::size_t f = 0; f < frames; f += static_cast<std::size_t>(edge_stride)) {
        edges.clear();
        motion.edges_at(kept[f], edges);
        for (const GraphEdge& e : edges) push(e);
        offsets.push_back(offsets.back() + static_cast<std::uint32_t>(edges.size()));
      }
    }
    graph = "{\"name\":";
    graph += json::quote(motion.graph_name);
    add_field(graph, "time_varying", motion.edges_time_varying ? "true" : "false");
    add_field(graph, "edge_stride", std::to_string(edge_stride));
    add_field(graph, "index_bytes", wide ? "4" : "2");
    if (wide)
      add_array(graph, "pairs", pairs32);
    else
      add_array(graph, "pairs", pairs16);
    add_array(graph, "offsets", offsets);
    graph += '}';
  }

  std::string obstacles = "[";
  for (const RenderObstacle& o : motion.scene.obstacles) {
    if (obstacles.size() > 1) obstacles += ',';
    if (o.kind == RenderObstacle::Kind::circle) {
      obstacles += "{\"circle\":[";
      obstacles += num(o.center.x);
      obstacles += ',';
      obstacles += num(o.center.y);
      obstacles += ',';
      obstacles += num(o.radius);
      obstacles += "]}";
    } else {
      obstacles += "{\"polygon\":";
      obstacles += point_list(o.vertices);
      obstacles += '}';
    }
  }
  obstacles += ']';

  std::string colours = "[";
  for (int i = 0; i < n; ++i) {
    if (i > 0) colours += ',';
    colours += '"';
    colours += hex(robot_colour(i, n));
    colours += '"';
  }
  colours += ']';

  const double duration = recording.time.back() - recording.time.front();
  const double trail =
      options.trail_seconds > 0 ? options.trail_seconds : default_trail_seconds(duration);
  const double speed = options.speed > 0 ? options.speed : default_speed(recording);
  std::string data = "{\"format\":\"swarmbox-replay-1\"";
  add_field(data, "title", json::quote(motion.scene.title));
  add_field(data, "robots", std::to_string(n));
  add_field(data, "frames", std::to_string(frames));
  add_field(data, "recorded_samples", std::to_string(samples));
  add_field(data, "stride", std::to_string(stride));
  add_field(data, "trail", num(trail));
  add_field(data, "speed", num(speed));
  add_field(data, "radius", num(motion.scene.robot_radius));
  add_field(data, "footprint", point_list(motion.scene.footprint));
  if (!motion.scene.bodies.empty()) {  // mixed robots: each robot's own body
    std::string radii = "[", footprints = "[";
    for (std::size_t i = 0; i < motion.scene.bodies.size(); ++i) {
      radii += (i ? "," : "") + num(motion.scene.bodies[i].radius);
      footprints += (i ? "," : "") + point_list(motion.scene.bodies[i].footprint);
    }
    add_field(data, "radii", radii + "]");
    add_field(data, "footprints", footprints + "]");
  }
  add_field(data, "colours", colours);
  add_field(data, "obstacles", obstacles);
  add_field(data, "graph", graph);
  add_array(data, "time", time);
  add_array(data, "x", x);
  add_array(data, "y", y);
  add_array(data, "theta", theta);
  add_array(data, "u", u);
  add_array(data, "omega", omega);
  add_array(data, "u_cmd", u_cmd);
  add_array(data, "omega_cmd", omega_cmd);
  add_array(data, "mode", mode);
  data += '}';
  // Inside <script> no "</script>" may appear: '<' only occurs inside JSON strings, where
  // \u003c means the same.
  std::string safe;
  safe.reserve(data.size());
  for (char ch : data) {
    if (ch == '<')
      safe += "\\u003c";
    else
      safe += ch;
  }

  const std::string_view page(kReplayPage);
  const std::size_t at = page.find(kDataMarker);
  if (at == std::string_view::npos) throw std::logic_error("replay page template has no marker");
  std::string html;
  html.reserve(page.size() + safe.size());
  html.append(page.substr(0, at)).append(safe).append(page.substr(at + kDataMarker.size()));
  if (report != nullptr) {
    report->frames = static_cast<int>(frames);
    report->stride = stride;
    report->edge_stride = edge_stride;
    report->bytes = html.size();
  }
  return html;
}

ReplayReport write_replay_html(const Recording& recording, const MotionScene& motion,
                               const ReplayOptions& options, const std::string& path) {
  ReplayReport report;
  const std::string html = replay_html(recording, motion, options, &report);
  try {
    write_file_atomically(path, html);
  } catch (const RuntimeFailure& failure) {
    throw RenderError(failure.what());
  }
  return report;
}

}  // namespace swarmbox::render
