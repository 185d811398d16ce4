// `swarmbox render DIR --video FILE --html FILE`: the app's side of the moving views. It gives
// render/ the communication graph's edges (recomputed from scenario.yaml: render/ never sees
// the sensing layer) and draws the progress bar.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "render/motion.hpp"
#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox::app {

struct MotionOutputOptions {
  std::string video;  ///< .mp4 or .gif; empty = none
  std::string html;   ///< the replay page; empty = none
  double fps = 25.0;
  double speed = 0.0;   ///< 0 = the whole run in <= 20 s
  double trail = 0.0;   ///< s; 0 = a fifth of the run
  bool follow = false;  ///< the video's view follows the group
  int width = 0;        ///< px; 0 = the video format's default
  int height = 0;
  bool quiet = false;

  bool any() const { return !video.empty() || !html.empty(); }
};

/// Adds --video, --html, --fps, --speed, --trail and --follow to `render`.
void add_motion_options(CLI::App& render, MotionOutputOptions& options);

/// The scene plus the graph: static graphs (complete, ring, edges) as one edge list, k_nearest
/// and disk recomputed from each sample's positions with the simulator's own CommunicationGraph.
render::MotionScene motion_scene_of(const Scenario& scenario, const Recording& recording,
                                    render::RenderScene scene);

/// Checks the names and numbers before anything is drawn (InputError).
void check_motion_options(const MotionOutputOptions& options);

/// Writes the video and/or the replay page; prints "wrote FILE (...)" unless quiet.
void write_motion_outputs(const MotionOutputOptions& options, const Scenario& scenario,
                          const Recording& recording, const render::RenderScene& scene);

}  // namespace swarmbox::app
