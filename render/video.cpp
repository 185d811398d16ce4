#include "render/video.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "render/font.hpp"
#include "render/raster.hpp"
#include "render/render_error.hpp"
#include "render/video_encoder.hpp"
#include "render/video_frame.hpp"
#include "sim/base/atomic_file.hpp"
#include "sim/base/errors.hpp"

namespace swarmbox::render {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

VideoFormat video_format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".mp4") return VideoFormat::mp4;
  if (ext == ".gif") return VideoFormat::gif;
  throw InputError("render: --video " + path + ": the name must end in .mp4 (H.264) or .gif, got " +
                   (ext.empty() ? std::string("no extension") : "\"" + ext + "\""));
}

VideoReport write_video(const Recording& recording, const MotionScene& motion,
                        const VideoOptions& options, const std::string& path) {
  const VideoFormat format = video_format_of(path);
  VideoReport report;
  report.width = options.width > 0 ? options.width : format == VideoFormat::mp4 ? 1280 : 800;
  report.height = options.height > 0 ? options.height : format == VideoFormat::mp4 ? 720 : 450;
  if (format == VideoFormat::mp4) {
    report.width -= report.width % 2;
    report.height -= report.height % 2;
  }
  if (format == VideoFormat::gif && options.fps > 50.0)
    throw InputError(
        "render: --fps for a GIF must be at most 50 (browsers slow shorter frame "
        "delays down), got " +
        std::to_string(options.fps));
  if (options.trail_seconds < 0.0)
    throw InputError("render: --trail must be >= 0 s, got " +
                     std::to_string(options.trail_seconds));
  const FramePlan plan = plan_frames(recording, options.fps, options.speed);
  report.fps = plan.fps;
  report.speed = plan.speed;
  report.frames = static_cast<int>(plan.samples.size());
  report.seconds = plan.seconds();

  MotionFrameOptions frame_options;
  frame_options.width = report.width;
  frame_options.height = report.height;
  frame_options.trail_seconds = options.trail_seconds;
  frame_options.speed = plan.speed;
  frame_options.follow = options.follow;
  const Font font(find_font(options.font_path));
  MotionFrames frames(recording, motion, frame_options, font);  // checks the size and recording

  const std::string unavailable =
      format == VideoFormat::mp4 ? mp4_unavailable() : gif_unavailable();
  if (!unavailable.empty()) throw RenderError(unavailable);

  Rasterizer rasterize;
  const auto draw = [&](int sample) {
    return rasterize(frames.frame(sample), font, options.supersample);
  };
  // Fail before drawing hundreds of frames, not after.
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw RenderError("render: cannot write " + path + ": folder " + folder.string() +
                      " does not exist");
  std::unique_ptr<FrameSink> sink;
  if (format == VideoFormat::mp4) {
    sink = open_mp4(report.width, report.height, plan.fps);
  } else {
    // One palette for the whole GIF, from five frames spread over the run.
    std::vector<Image> samples;
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0})
      samples.push_back(draw(plan.samples[static_cast<std::size_t>(
          std::lround(f * static_cast<double>(plan.samples.size() - 1)))]));
    sink = open_gif(report.width, report.height, plan.fps,
                    Palette::for_images(samples, Palette::kMaxColours));
  }
  for (std::size_t k = 0; k < plan.samples.size(); ++k) {
    sink->add(draw(plan.samples[k]));
    if (options.progress)
      options.progress(static_cast<double>(k + 1) / static_cast<double>(plan.samples.size()));
  }
  const std::string bytes = sink->finish();
  sink.reset();
  try {
    write_file_atomically(path, bytes);
  } catch (const RuntimeFailure& failure) {
    throw RenderError(failure.what());  // as write_png: a renderer's failure to the caller
  }
  report.bytes = bytes.size();
  return report;
}

}  // namespace swarmbox::render
