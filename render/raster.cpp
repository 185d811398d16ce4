#include "render/raster.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <variant>

#include "render/gl_context.hpp"
#include "render/tessellate.hpp"

namespace swarmbox::render {

namespace {

// Off-screen buffers stay within what llvmpipe accepts and a modest amount of memory.
constexpr long kMaxBufferSide = 8192;          // px
constexpr int kMaxSupersample = 16;            // the box filter sums s rows of bytes in 16 bits
constexpr long kMaxBufferPixels = 40'000'000;  // 160 MB of RGBA

/// Collects coloured triangles and hands them to GL in large draw calls (order kept).
class TriangleBatch {
 public:
  explicit TriangleBatch(OffscreenGl& gl) : gl_(gl) {}
  ~TriangleBatch() { flush(); }
  /// Runs tessellate(xy) to append triangles, then colours the new vertices.
  template <class Tessellate>
  void add(Colour colour, Tessellate&& tessellate) {
    const std::size_t before = xy_.size();
    tessellate(xy_);
    for (std::size_t v = before / 2; v < xy_.size() / 2; ++v)
      rgba_.insert(rgba_.end(), {colour.r, colour.g, colour.b, 255});
    if (xy_.size() > kFlushFloats) flush();
  }
  void flush() {
    gl_.fill_triangles(xy_, rgba_);
    xy_.clear();
    rgba_.clear();
  }

 private:
  static constexpr std::size_t kFlushFloats = 4'000'000;  // 2 M vertices, 24 MB
  OffscreenGl& gl_;
  std::vector<float> xy_;
  std::vector<std::uint8_t> rgba_;
};

/// Maps a layer's coordinates to buffer pixels: world via the viewport, or output px; then x s.
struct ToBuffer {
  const Viewport* viewport;  ///< nullptr = already output px
  double s;
  double length_scale;  ///< world length -> buffer px (for world radii)

  Point operator()(Point p) const {
    if (viewport) p = viewport->to_pixel(p);
    return {p.x * s, p.y * s};
  }
};

void draw_shape(const Shape& shape, const ToBuffer& to, TriangleBatch& batch,
                std::vector<Point>& scratch) {
  const double s = to.s;
  const auto stroke = [&](const std::vector<Point>& points, bool closed, const Stroke& st) {
    std::optional<Dash> dash;
    if (st.dash) dash = Dash{st.dash->on_px * s, st.dash->off_px * s};
    batch.add(st.colour, [&](std::vector<float>& xy) {
      stroke_polyline(points, closed, st.width_px * s, dash, xy);
    });
  };
  if (const auto* line = std::get_if<Polyline>(&shape)) {
    scratch.clear();
    for (Point p : line->points) scratch.push_back(to(p));
    stroke(scratch, line->closed, line->stroke);
  } else if (const auto* polygon = std::get_if<Polygon>(&shape)) {
    scratch.clear();
    for (Point p : polygon->vertices) scratch.push_back(to(p));
    if (polygon->fill)
      batch.add(*polygon->fill, [&](std::vector<float>& xy) { fill_polygon(scratch, xy); });
    if (polygon->outline) stroke(scratch, true, *polygon->outline);
  } else if (const auto* circle = std::get_if<Circle>(&shape)) {
    const Point centre = to(circle->centre);
    const double radius =
        circle->radius_in_pixels ? circle->radius * s : circle->radius * to.length_scale;
    if (circle->fill)
      batch.add(*circle->fill, [&](std::vector<float>& xy) { fill_disc(centre, radius, xy); });
    if (circle->outline) {
      if (circle->outline->dash) {
        stroke(circle_points(centre, radius), true, *circle->outline);
      } else {
        const double width = circle->outline->width_px * s;
        batch.add(circle->outline->colour,
                  [&](std::vector<float>& xy) { stroke_ring(centre, radius, width, xy); });
      }
    }
  }
}

/// What box_filter reads and writes: the GL buffer (RGBA, bottom row first), the output size,
/// a row of 16-bit sums (width x s x 4), the rounded means by sum and the RGB output.
struct BoxFilterRows {
  const std::uint8_t* rgba;
  int width, height;
  std::uint16_t* sums;
  const std::uint8_t* mean_of;
  std::uint8_t* out;
};

/// The box filter at supersample s: kS = s known when compiling, or 0 (s at run time).
template <int kS>
void box_filter(const BoxFilterRows& in, int s_at_run_time) {
  const std::size_t s =
      kS > 0 ? static_cast<std::size_t>(kS) : static_cast<std::size_t>(s_at_run_time);
  const std::size_t width = static_cast<std::size_t>(in.width);
  const std::size_t buffer_row = width * s * 4;  // bytes
  std::uint16_t* sums = in.sums;                 // at most 255 s (kMaxSupersample)
  for (std::size_t y = 0; y < static_cast<std::size_t>(in.height); ++y) {
    const std::uint8_t* first =
        in.rgba + ((static_cast<std::size_t>(in.height) - 1 - y) * s) * buffer_row;
    for (std::size_t k = 0; k < buffer_row; ++k) sums[k] = first[k];
    for (std::size_t dy = 1; dy < s; ++dy) {
      const std::uint8_t* row = first + dy * buffer_row;
      for (std::size_t k = 0; k < buffer_row; ++k)
        sums[k] = static_cast<std::uint16_t>(sums[k] + row[k]);
    }
    std::uint8_t* out = in.out + y * width * 3;
    for (std::size_t x = 0; x < width; ++x) {
      const std::uint16_t* pixel = sums + x * s * 4;
      std::uint32_t r = 0, g = 0, b = 0;
      for (std::size_t dx = 0; dx < s; ++dx) {
        r += pixel[dx * 4];
        g += pixel[dx * 4 + 1];
        b += pixel[dx * 4 + 2];
      }
      out[x * 3] = in.mean_of[r];
      out[x * 3 + 1] = in.mean_of[g];
      out[x * 3 + 2] = in.mean_of[b];
    }
  }
}

}  // namespace

int effective_supersample(int width, int height, int requested) {
  int s = std::clamp(requested, 1, kMaxSupersample);
  while (s > 1 && (static_cast<long>(width) * s > kMaxBufferSide ||
                   static_cast<long>(height) * s > kMaxBufferSide ||
                   static_cast<long>(width) * height * s * s > kMaxBufferPixels))
    --s;
  return s;
}

Image rasterize(const DrawList& list, const Font& font, int supersample) {
  return Rasterizer()(list, font, supersample);
}

Rasterizer::Rasterizer() = default;
Rasterizer::~Rasterizer() = default;
Rasterizer::Rasterizer(Rasterizer&&) noexcept = default;
Rasterizer& Rasterizer::operator=(Rasterizer&&) noexcept = default;

void Rasterizer::prepare(int width, int height, int supersample) {
  const int s = effective_supersample(width, height, supersample);
  if (!gl_ || gl_->width() != width * s || gl_->height() != height * s) {
    gl_.reset();  // one context at a time
    gl_ = std::make_unique<OffscreenGl>(width * s, height * s);
  }
}

Image Rasterizer::operator()(const DrawList& list, const Font& font, int supersample) {
  prepare(list.width, list.height, supersample);
  const int s = effective_supersample(list.width, list.height, supersample);
  OffscreenGl& gl = *gl_;
  gl.make_current();
  gl.clear(list.background);
  std::vector<Point> scratch;
  {
    const PixelRect& plot = list.viewport.pixels();
    gl.clip(PixelRect{plot.left * s, plot.top * s, plot.right * s, plot.bottom * s});
    TriangleBatch batch(gl);
    const ToBuffer to{&list.viewport, static_cast<double>(s), list.viewport.scale_x() * s};
    for (const Shape& shape : list.data) draw_shape(shape, to, batch, scratch);
  }
  {
    gl.clip(std::nullopt);
    TriangleBatch batch(gl);
    const ToBuffer to{nullptr, static_cast<double>(s), static_cast<double>(s)};
    for (const Shape& shape : list.overlay) draw_shape(shape, to, batch, scratch);
  }
  const std::span<const std::uint8_t> rgba = gl.finish_and_read();  // bottom row first

  // Box filter: each output pixel is the mean of its s x s buffer pixels, rounded. The s rows
  // of an output row are summed first, whole rows at a time (the compiler vectorizes it), then
  // each pixel's s columns; the same integer sums as pixel by pixel, so the same bytes, in a
  // fraction of the time (docs/performance.md).
  Image image(list.width, list.height, list.background);
  const int n = s * s;
  column_sums_.resize(static_cast<std::size_t>(list.width) * static_cast<std::size_t>(s) * 4);
  // (sum + n / 2) / n for every sum an output channel can have: no division per pixel.
  mean_of_.resize(static_cast<std::size_t>(255 * n) + 1);
  for (std::size_t sum = 0; sum < mean_of_.size(); ++sum)
    mean_of_[sum] = static_cast<std::uint8_t>((sum + static_cast<std::size_t>(n / 2)) /
                                              static_cast<std::size_t>(n));
  const BoxFilterRows rows{rgba.data(),         list.width,      list.height,
                           column_sums_.data(), mean_of_.data(), image.rgb.data()};
  // The usual factors with the column count known to the compiler (their loops unrolled);
  // any other through the same code with s at run time.
  constexpr void (*kFilters[])(const BoxFilterRows&, int) = {
      box_filter<0>, box_filter<1>, box_filter<2>, box_filter<3>, box_filter<4>};
  kFilters[s <= 4 ? s : 0](rows, s);

  for (const Label& label : list.labels) font.draw(image, label);
  return image;
}

}  // namespace swarmbox::render
