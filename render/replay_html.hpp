// `swarmbox render DIR --html FILE.html`: one self-contained page that replays the run in a
// browser, offline: the page's script (render/replay_page.html, compiled in) and the run's data
// (base64 Float32/Uint8 arrays in a JSON block) in one file, no network access.
#pragma once

#include <cstdint>
#include <string>

#include "render/motion.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render {

struct ReplayOptions {
  /// Keep at most this many robot-samples (robots x frames); longer runs keep every k-th
  /// sample, and the page says so. 600,000 keep the page under about 25 MB.
  std::size_t max_robot_samples = 600'000;
  /// Keep at most this many recorded samples whatever the robot count.
  int max_frames = 4000;
  /// Graph edges of a time-varying graph: about this many (pairs over all frames, estimated from
  /// the first frame); beyond it only every k-th frame carries its edges and the frames between
  /// show the last ones.
  std::size_t max_edges = 2'000'000;
  double trail_seconds = 0.0;  ///< the page's initial trail; <= 0 = default_trail_seconds()
  double speed = 0.0;          ///< the page's initial speed; <= 0 = default_speed()
};

struct ReplayReport {
  int frames = 0;       ///< frames kept
  int stride = 1;       ///< every stride-th recorded sample is kept
  int edge_stride = 1;  ///< every edge_stride-th kept frame carries its own edges
  std::uintmax_t bytes = 0;
};

/// The page as text (for tests); write_replay_html() writes it atomically.
std::string replay_html(const Recording& recording, const MotionScene& motion,
                        const ReplayOptions& options, ReplayReport* report = nullptr);

ReplayReport write_replay_html(const Recording& recording, const MotionScene& motion,
                               const ReplayOptions& options, const std::string& path);

/// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string base64(const void* bytes, std::size_t size);

}  // namespace swarmbox::render
