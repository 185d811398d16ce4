// One frame of the video as a draw list: the phase plot's frame (title, axes, legend, same
// colours and fonts as trajectory.png) fixed over the whole run, and what moves: graph edges,
// fading trails (avoidance stretches over a light halo, as in the still), the robots as oriented
// bodies (an avoiding robot inside a dashed ring), robot ids, and a time stamp.
#pragma once

#include <vector>

#include "render/draw_list.hpp"
#include "render/figure.hpp"
#include "render/motion.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render {

struct MotionFrameOptions {
  int width = 1200;  ///< px
  int height = 900;  ///< px
  /// Trails show the last `trail_seconds` of each path, fading with age; <= 0 = a fifth of the
  /// run, at least 2 s.
  double trail_seconds = 0.0;
  /// Playback speed, shown next to the time stamp ("8x"); <= 0 = not shown.
  double speed = 0.0;
  /// Robot ids are written next to the robots up to this many robots.
  int max_id_labels = 20;
  /// The view follows the group (the robots' box over half a trail around each frame) instead of
  /// showing the whole run in one fixed frame.
  bool follow = false;
};

/// Builds the frames of one run; the fixed part (axes, legend, obstacle fills) is laid out once,
/// or for every frame when the view follows the group.
/// Throws InputError for an empty or inconsistent recording or an unusable size.
class MotionFrames {
 public:
  MotionFrames(const Recording& recording, const MotionScene& motion,
               const MotionFrameOptions& options, const TextMeasure& text);

  /// The frame showing recorded sample `sample`.
  DrawList frame(int sample);

  double trail_seconds() const { return trail_seconds_; }

 private:
  DrawList make_base(const Box& data) const;
  void add_edges(DrawList& list, int sample);
  void add_trails(DrawList& list, int sample) const;
  void add_robots(DrawList& list, int sample) const;
  void add_time_stamp(DrawList& list, int sample) const;

  const Recording& recording_;
  const MotionScene& motion_;
  MotionFrameOptions options_;
  const TextMeasure& text_;
  FigureStyle style_;
  FrameSpec spec_;
  DrawList base_;            ///< the fixed view's frame (unused when following)
  std::vector<Box> follow_;  ///< the following view's data box per sample
  double trail_seconds_ = 0.0;
  double line_px_ = 1.0;
  std::vector<GraphEdge> edges_;
  bool static_edges_loaded_ = false;
};

/// Default trail length for a run of `duration` seconds: a fifth of it, at least 2 s.
double default_trail_seconds(double duration);

}  // namespace swarmbox::render
