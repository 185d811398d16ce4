// `swarmbox render DIR --video FILE.mp4|FILE.gif`: the run as a moving picture, from the
// recording alone (render/video_frame.hpp draws each frame, render/video_encoder.hpp encodes).
//
//   VideoOptions options;  // 25 fps, the whole run in <= 20 s
//   const VideoReport report = write_video(recording, motion, options, "out/fig7/fig7.mp4");
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "render/motion.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render {

enum class VideoFormat { mp4, gif };

/// The format a video file name asks for (.mp4 or .gif, any case); InputError otherwise.
VideoFormat video_format_of(const std::string& path);

struct VideoOptions {
  /// Frame size, px; <= 0 = the format's default (MP4 1280 x 720, GIF 800 x 450). MP4 sizes are
  /// rounded down to even numbers (H.264 in 4:2:0 needs them).
  int width = 0;
  int height = 0;
  double fps = 25.0;           ///< frames per second of video (GIF: at most 50)
  double speed = 0.0;          ///< run seconds per video second; <= 0 = default_speed()
  double trail_seconds = 0.0;  ///< <= 0 = default_trail_seconds()
  bool follow = false;         ///< the view follows the group (MotionFrameOptions::follow)
  int supersample = 2;         ///< anti-aliasing, as RenderOptions::supersample
  std::string font_path;       ///< as RenderOptions::font_path
  /// Called after each frame with the fraction done (0..1]; may be empty.
  std::function<void(double)> progress;
};

struct VideoReport {
  int frames = 0;
  double seconds = 0.0;  ///< length of the video
  double fps = 0.0;
  double speed = 0.0;
  int width = 0;
  int height = 0;
  std::uintmax_t bytes = 0;
};

/// Encodes the video in memory and writes it to `path` with write_file_atomically.
/// Bad options throw InputError before anything is drawn; a missing encoder, font or GL context,
/// or an unwritable file throw RenderError.
VideoReport write_video(const Recording& recording, const MotionScene& motion,
                        const VideoOptions& options, const std::string& path);

}  // namespace swarmbox::render
