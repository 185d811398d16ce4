// Frames -> the bytes of a video file, in memory (the caller writes them with
// write_file_atomically, like every file swarmbox writes). The two encoders are the only users
// of their libraries: mp4_writer.cpp (H.264 in MP4 through libavcodec/libavformat, normally
// libx264) and gif_writer.cpp (giflib). A build without one of them still compiles: its open_*
// throws a RenderError saying what to install (see docs/render.md).
#pragma once

#include <memory>
#include <string>

#include "render/image.hpp"
#include "render/palette.hpp"

namespace swarmbox::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Appends one frame (the size given when opened), shown for 1 / fps seconds.
  virtual void add(const Image& frame) = 0;
  /// Flushes the encoder and returns the whole file; nothing may be added after.
  virtual std::string finish() = 0;
};

/// Empty when this build can write MP4 (H.264), else a sentence saying why not and what to do.
std::string mp4_unavailable();
/// Empty when this build can write GIF, else why not.
std::string gif_unavailable();

/// H.264 (yuv420p, CRF 23, x264's "animation" tuning) in an MP4 with its index at the front
/// (plays while it downloads). width and height must be even. Throws RenderError.
std::unique_ptr<FrameSink> open_mp4(int width, int height, double fps);

/// An endlessly looping GIF with one global colour table (`palette`, index 255 transparent):
/// each frame stores only the rectangle that changed, unchanged pixels in it transparent, and
/// a frame equal to the one before lengthens it. fps <= 50 (browsers slow shorter delays down).
std::unique_ptr<FrameSink> open_gif(int width, int height, double fps, Palette palette);

}  // namespace swarmbox::render
