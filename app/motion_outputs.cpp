#include "app/motion_outputs.hpp"

#include <cstdio>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "app/progress.hpp"
#include "render/replay_html.hpp"
#include "render/video.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"
#include "sim/sensing/graph.hpp"

namespace swarmbox::app {

namespace {

std::string graph_name(const GraphSpec& graph) {
  std::string name = to_string(graph.kind);
  if (graph.kind == GraphKind::k_nearest) name += ", k = " + std::to_string(graph.k);
  if (graph.kind == GraphKind::disk) name += ", r = " + number_text(graph.radius) + " m";
  return name;
}

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= 1'000'000) return fixed_number(static_cast<double>(bytes) / 1e6, 1) + " MB";
  return fixed_number(static_cast<double>(bytes) / 1e3, 0) + " kB";
}

}  // namespace

void add_motion_options(CLI::App& render, MotionOutputOptions& options) {
  render
      .add_option("--video", options.video,
                  "Write the run as a video: FILE.mp4 (H.264) or FILE.gif; robots, trails, "
                  "avoidance mode, graph edges and a time stamp. With --video/--html alone no "
                  "PNG is written (add -o or --plots for one)")
      ->type_name("FILE");
  render
      .add_option("--html", options.html,
                  "Write a self-contained replay page (open it in any browser, offline)")
      ->type_name("FILE");
  render.add_option("--fps", options.fps, "Video frames per second (GIF: at most 50)")
      ->capture_default_str();
  render
      .add_option("--speed", options.speed,
                  "Run seconds per video second (default: the whole run in at most 20 s, never "
                  "faster than needed)")
      ->type_name("X");
  render
      .add_option("--trail", options.trail,
                  "Trail length in the video, run seconds (default: a fifth of the run)")
      ->type_name("SECONDS");
  render.add_flag("--follow", options.follow,
                  "The video's view follows the group instead of showing the whole run");
}

void check_motion_options(const MotionOutputOptions& options) {
  std::vector<std::string> problems;
  if (!options.video.empty()) {
    try {
      render::video_format_of(options.video);
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.messages().begin(), e.messages().end());
    }
  }
  if (!(options.fps > 0.0 && options.fps <= 120.0))
    problems.push_back("render: --fps must be in (0, 120], got " + std::to_string(options.fps));
  if (options.speed < 0.0)
    problems.push_back("render: --speed must be > 0, got " + std::to_string(options.speed));
  if (options.trail < 0.0)
    problems.push_back("render: --trail must be >= 0 s, got " + std::to_string(options.trail));
  if (!problems.empty()) throw InputError(problems);
}

render::MotionScene motion_scene_of(const Scenario& scenario, const Recording& recording,
                                    render::RenderScene scene) {
  render::MotionScene motion;
  motion.scene = std::move(scene);
  motion.graph_name = graph_name(scenario.graph);
  auto graph = std::make_shared<CommunicationGraph>(scenario);
  motion.edges_time_varying = graph->time_varying();
  auto positions = std::make_shared<std::vector<Eigen::Vector2d>>();
  auto rows = std::make_shared<std::vector<std::vector<int>>>();
  const Recording* rec = &recording;
  // Scenario robot number -> recorded robot (-1: not recorded, record.robots).
  auto local =
      std::make_shared<std::vector<int>>(static_cast<std::size_t>(scenario.robot_count()), -1);
  for (int i = 0; i < recording.robot_count; ++i)
    (*local)[static_cast<std::size_t>(recording.robot_id(i))] = i;
  if (recording.has_edges()) {
    // Recorded per sample (trajectory.h5): drawn as recorded, between the recorded robots.
    motion.edges_at = [rows, rec, local](int sample, std::vector<render::GraphEdge>& out) {
      rows->assign(static_cast<std::size_t>(rec->robot_count), {});
      for (const RecordedEdge& edge : rec->edges_of(sample)) {
        const int from = (*local)[static_cast<std::size_t>(edge[0])];
        const int to = (*local)[static_cast<std::size_t>(edge[1])];
        if (from >= 0 && to >= 0) (*rows)[static_cast<std::size_t>(from)].push_back(to);
      }
      const std::vector<render::GraphEdge> edges = render::undirected_edges(*rows);
      out.insert(out.end(), edges.begin(), edges.end());
    };
    return motion;
  }
  motion.edges_at = [graph, positions, rows, rec, local](int sample,
                                                         std::vector<render::GraphEdge>& out) {
    const int n = rec->robot_count;
    // (A time-varying graph of a subset is always recorded: this recomputes it for all robots.)
    if (graph->time_varying() && n == graph->robot_count()) {
      positions->resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const RobotSample& s = rec->at(sample, i);
        (*positions)[static_cast<std::size_t>(i)] = {s.x, s.y};
      }
      graph->update(*positions);
    }
    rows->assign(static_cast<std::size_t>(n), {});
    for (int i = 0; i < n; ++i)
      for (int j : graph->neighbours(rec->robot_id(i)))
        if (const int to = (*local)[static_cast<std::size_t>(j)]; to >= 0)
          (*rows)[static_cast<std::size_t>(i)].push_back(to);
    const std::vector<render::GraphEdge> edges = render::undirected_edges(*rows);
    out.insert(out.end(), edges.begin(), edges.end());
  };
  return motion;
}

void write_motion_outputs(const MotionOutputOptions& options, const Scenario& scenario,
                          const Recording& recording, const render::RenderScene& scene) {
  const render::MotionScene motion = motion_scene_of(scenario, recording, scene);
  if (!options.video.empty()) {
    render::VideoOptions video;
    video.width = options.width;
    video.height = options.height;
    video.fps = options.fps;
    video.speed = options.speed;
    video.trail_seconds = options.trail;
    video.follow = options.follow;
    ProgressBar bar("video", options.quiet);
    video.progress = [&bar](double fraction) { bar.update(fraction); };
    const render::VideoReport report = render::write_video(recording, motion, video, options.video);
    bar.finish();
    if (!options.quiet)
      std::printf("wrote %s (%d frames, %d x %d, %.1f s at %g fps, %gx speed, %s)\n",
                  options.video.c_str(), report.frames, report.width, report.height, report.seconds,
                  report.fps, report.speed, size_text(report.bytes).c_str());
  }
  if (!options.html.empty()) {
    render::ReplayOptions replay;
    replay.speed = options.speed;
    replay.trail_seconds = options.trail;
    const render::ReplayReport report =
        render::write_replay_html(recording, motion, replay, options.html);
    if (!options.quiet) {
      std::printf("wrote %s (%d frames", options.html.c_str(), report.frames);
      if (report.stride > 1) std::printf(", 1 in %d recorded samples (decimated)", report.stride);
      std::printf(", %s)\n", size_text(report.bytes).c_str());
    }
  }
}

}  // namespace swarmbox::app
