// The one place that touches OSMesa and OpenGL: an off-screen RGBA context in main memory (Mesa's
// software rasteriser; no DISPLAY, no GPU), filled with opaque triangles and read back.
// Anti-aliasing is done by the caller (supersampling), so GL only ever fills opaque triangles
// and the result is the same on every machine that runs the same Mesa.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/colour.hpp"
#include "render/geometry.hpp"

struct osmesa_context;  // OSMesaContext, without pulling <GL/osmesa.h> into every file

namespace swarmbox::render {

class OffscreenGl {
 public:
  /// Creates and makes current a width x height context; throws RenderError if OSMesa cannot.
  OffscreenGl(int width, int height);
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// "Mesa ... llvmpipe ...", GL_VERSION: for the bench report.
  std::string renderer() const;

  /// Makes this the current context again (another OffscreenGl may have been made since).
  void make_current();
  void clear(Colour colour);
  /// Later triangles only touch pixels inside `rect` (px, y down); nullopt = whole image.
  void clip(const std::optional<PixelRect>& rect);
  /// Triangles in pixel coordinates (x right, y down; 6 floats per triangle), each vertex with
  /// its RGBA colour (4 bytes; a triangle's three are equal). Drawn in order: later triangles
  /// cover earlier ones.
  void fill_triangles(std::span<const float> xy, std::span<const std::uint8_t> rgba);
  /// Finishes drawing and returns the pixels: RGBA8, width * height * 4 bytes, BOTTOM row
  /// first (GL's order; no copy). Valid until the next draw call or the context's end.
  std::span<const std::uint8_t> finish_and_read();

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;  ///< OSMesa draws here (bottom row first)
  osmesa_context* context_ = nullptr;
};

}  // namespace swarmbox::render
