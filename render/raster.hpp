// Draw list -> pixels: tessellate every shape, fill the triangles with OffscreenGl at
// `supersample` times the output size, box-filter down (anti-aliasing), then blend the labels.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/draw_list.hpp"
#include "render/font.hpp"
#include "render/image.hpp"

namespace swarmbox::render {

/// The supersampling factor actually used: `requested` (at most 16), lowered until the
/// off-screen buffer fits the GL size limit and a memory budget (at least 1).
int effective_supersample(int width, int height, int requested);

Image rasterize(const DrawList& list, const Font& font, int supersample);

class OffscreenGl;

/// rasterize() for many draw lists of one size (the frames of a video): keeps its GL context and
/// buffer from one call to the next instead of making them anew.
class Rasterizer {
 public:
  Rasterizer();
  ~Rasterizer();
  Rasterizer(Rasterizer&&) noexcept;
  Rasterizer& operator=(Rasterizer&&) noexcept;
  Image operator()(const DrawList& list, const Font& font, int supersample);
  /// Makes the GL context and buffer that a draw list of this size needs now (on this thread,
  /// which must be the one that draws), so that the first call draws only. Throws RenderError.
  void prepare(int width, int height, int supersample);

 private:
  std::unique_ptr<OffscreenGl> gl_;
  std::vector<std::uint16_t> column_sums_;  // the box filter's row of sums, kept between calls
  std::vector<std::uint8_t> mean_of_;       // and its rounded means by sum
};

}  // namespace swarmbox::render
