#include "render/gl_context.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>

#include "render/render_error.hpp"

namespace swarmbox::render {

OffscreenGl::OffscreenGl(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw RenderError("off-screen GL: bad size " + std::to_string(width) + " x " +
                      std::to_string(height));
  // Colour only: no depth, stencil or accumulation buffer (draw order is the painter's order).
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (context_ == nullptr)
    throw RenderError(
        "off-screen GL: OSMesaCreateContextExt failed (is Mesa's libosmesa6 installed?)");
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    throw RenderError("off-screen GL: OSMesaMakeCurrent failed for " + std::to_string(width) +
                      " x " + std::to_string(height) + " px (larger than the GL limit?)");
  }
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, height, 0.0, -1.0, 1.0);  // pixel coordinates, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  // One draw call holds many colours (per-vertex colour): a colour change costs no GL call.
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
}

OffscreenGl::~OffscreenGl() {
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

std::string OffscreenGl::renderer() const {
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

void OffscreenGl::make_current() {
  if (OSMesaGetCurrentContext() != context_ &&
      !OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("off-screen GL: OSMesaMakeCurrent failed");
}

void OffscreenGl::clear(Colour colour) {
  glClearColor(colour.r / 255.0f, colour.g / 255.0f, colour.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void OffscreenGl::clip(const std::optional<PixelRect>& rect) {
  if (!rect) {
    glDisable(GL_SCISSOR_TEST);
    return;
  }
  const int left = static_cast<int>(std::floor(rect->left));
  const int top = static_cast<int>(std::floor(rect->top));
  const int right = static_cast<int>(std::ceil(rect->right));
  const int bottom = static_cast<int>(std::ceil(rect->bottom));
  glEnable(GL_SCISSOR_TEST);
  glScissor(left, height_ - bottom, right - left, bottom - top);  // GL's y grows upwards
}

void OffscreenGl::fill_triangles(std::span<const float> xy, std::span<const std::uint8_t> rgba) {
  if (xy.size() < 6 || rgba.size() * 2 != xy.size() * 4) return;
  glVertexPointer(2, GL_FLOAT, 0, xy.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xy.size() / 2));
}

std::span<const std::uint8_t> OffscreenGl::finish_and_read() {
  glFinish();
  return buffer_;
}

}  // namespace swarmbox::render
