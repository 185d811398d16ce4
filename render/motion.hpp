// What the moving views of a run (the video and the replay page) share: the communication
// graph's edges at each sample (computed by the app: render/ never sees the sensing layer), and
// which recorded samples become frames for a frame rate and a playback speed.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render {

struct MotionScene {
  RenderScene scene;
  /// Fills `out` with the graph's edges at recorded sample `sample` (each pair once); empty =
  /// no graph is drawn.
  std::function<void(int sample, std::vector<GraphEdge>& out)> edges_at;
  /// Whether the edges change along the run (k_nearest, disk); a static graph is asked once.
  bool edges_time_varying = false;
  /// The graph as the legend names it, e.g. "ring" or "k_nearest, k = 3".
  std::string graph_name;
};

/// Playback: `speed` seconds of the run per second of video, shown at `fps` frames per second.
struct FramePlan {
  double fps = 25.0;
  double speed = 1.0;
  std::vector<int> samples;  ///< the recorded sample shown by each frame, in order
  /// Length of the video, s (frames / fps).
  double seconds() const { return static_cast<double>(samples.size()) / fps; }
};

/// Playback speed that shows the whole run in at most `max_seconds` of video and never faster
/// than needed: max(1, duration / max_seconds).
double default_speed(const Recording& recording, double max_seconds = 20.0);

/// One frame every speed / fps seconds of run time from the first sample, each showing the
/// latest sample at or before its time; the last frame shows the last sample. `speed` <= 0 means
/// default_speed(). Throws InputError for fps outside (0, 120] or an empty recording.
FramePlan plan_frames(const Recording& recording, double fps, double speed);

/// Edge list of a static graph: every pair (i, j) of `neighbours` once, as a < b, sorted.
std::vector<GraphEdge> undirected_edges(const std::vector<std::vector<int>>& neighbours);

}  // namespace swarmbox::render
