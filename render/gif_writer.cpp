#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/render_error.hpp"
#include "render/video_encoder.hpp"

#if SWARMBOX_HAVE_GIFLIB
#include <gif_lib.h>
#endif

namespace swarmbox::render {

#if SWARMBOX_HAVE_GIFLIB

namespace {

constexpr int kTransparent = 255;  // the index that leaves the previous frame's pixel

class GifWriter final : public FrameSink {
 public:
  GifWriter(int width, int height, double fps, Palette palette)
      : width_(width), height_(height), fps_(fps), palette_(std::move(palette)) {
    int error = 0;
    gif_ = EGifOpen(&bytes_, append, &error);
    if (gif_ == nullptr) fail(error);
    EGifSetGifVersion(gif_, true);
    ColorMapObject* map = GifMakeMapObject(256, nullptr);
    if (map == nullptr) fail(E_GIF_ERR_NOT_ENOUGH_MEM);
    const std::vector<Colour>& colours = palette_.colours();
    for (int k = 0; k < 256; ++k) {
      const Colour c =
          k < static_cast<int>(colours.size()) ? colours[static_cast<std::size_t>(k)] : Colour{};
      map->Colors[k] = GifColorType{c.r, c.g, c.b};
    }
    const int put = EGifPutScreenDesc(gif_, width, height, 8, 0, map);
    GifFreeMapObject(map);
    if (put == GIF_ERROR) fail(gif_->Error);
    // NETSCAPE2.0: loop for ever.
    unsigned char loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR)
      fail(gif_->Error);
  }

  ~GifWriter() override {
    if (gif_ != nullptr) {
      int ignored = 0;
      EGifCloseFile(gif_, &ignored);
    }
  }

  void add(const Image& image) override {
    palette_.map(image, current_);
    // Delays are whole centiseconds; rounding the frame's end time keeps the total exact.
    const int end_cs = static_cast<int>(std::lround(100.0 * static_cast<double>(++frames_) / fps_));
    const int delay = end_cs - shown_cs_;
    shown_cs_ = end_cs;
    if (!pending_.empty() && current_ == pending_) {
      pending_delay_ += delay;  // nothing moved: show the pending frame longer
      return;
    }
    flush_pending();
    pending_.swap(current_);
    pending_delay_ = delay;
  }

  std::string finish() override {
    flush_pending();
    int error = 0;
    const int closed = EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    if (closed == GIF_ERROR) fail(error);
    return std::move(bytes_);
  }

 private:
  static int append(GifFileType* gif, const GifByteType* data, int length) {
    static_cast<std::string*>(gif->UserData)
        ->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
    return length;
  }

  [[noreturn]] static void fail(int error) {
    throw RenderError(std::string("render: GIF encoder: ") + GifErrorString(error));
  }

  /// Writes the pending frame: the rectangle where it differs from what is on screen.
  void flush_pending() {
    if (pending_.empty()) return;
    int left = 0, top = 0, right = width_ - 1, bottom = height_ - 1;
    const bool first = on_screen_.empty();
    if (!first) {
      left = width_, top = height_, right = -1, bottom = -1;
      for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
          const std::size_t p = static_cast<std::size_t>(y) * width_ + x;
          if (pending_[p] == on_screen_[p]) continue;
          left = std::min(left, x), right = std::max(right, x);
          top = std::min(top, y), bottom = std::max(bottom, y);
        }
      if (right < 0) left = right = top = bottom = 0;  // identical: one transparent pixel
    }
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = pending_delay_;
    control.TransparentColor = first ? NO_TRANSPARENT_COLOR : kTransparent;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) ==
            GIF_ERROR ||
        EGifPutImageDesc(gif_, left, top, right - left + 1, bottom - top + 1, false, nullptr) ==
            GIF_ERROR)
      fail(gif_->Error);
    row_.resize(static_cast<std::size_t>(right - left + 1));
    for (int y = top; y <= bottom; ++y) {
      for (int x = left; x <= right; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * width_ + x;
        row_[static_cast<std::size_t>(x - left)] =
            !first && pending_[p] == on_screen_[p] ? kTransparent : pending_[p];
      }
      if (EGifPutLine(gif_, row_.data(), static_cast<int>(row_.size())) == GIF_ERROR)
        fail(gif_->Error);
    }
    on_screen_ = pending_;
    pending_.clear();
  }

  std::string bytes_;
  int width_, height_;
  double fps_;
  Palette palette_;
  GifFileType* gif_ = nullptr;
  std::vector<std::uint8_t> current_, pending_, on_screen_;
  std::vector<GifPixelType> row_;
  int pending_delay_ = 0;
  long frames_ = 0;
  int shown_cs_ = 0;
};

}  // namespace

std::string gif_unavailable() {
  return "";
}

std::unique_ptr<FrameSink> open_gif(int width, int height, double fps, Palette palette) {
  return std::make_unique<GifWriter>(width, height, fps, std::move(palette));
}

#else  // built without giflib

std::string gif_unavailable() {
  return "render: this swarmbox was built without giflib, so it cannot write GIF; install "
         "libgif-dev (Debian) and rebuild, or write an MP4 instead: --video FILE.mp4";
}

std::unique_ptr<FrameSink> open_gif(int, int, double, Palette) {
  throw RenderError(gif_unavailable());
}

#endif

}  // namespace swarmbox::render
