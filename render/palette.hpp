// A fixed 8-bit palette for GIF frames: the colours a figure uses often (background, text,
// robot colours, obstacle grey) kept exactly, the rest (anti-aliased edges, faded trails) by
// median cut, chosen once from a few sample frames so every frame of a GIF shares one global
// colour table. No dithering: flat figure colours compress well and do not flicker.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "render/colour.hpp"
#include "render/image.hpp"

namespace swarmbox::render {

class Palette {
 public:
  /// At most 255 colours: a GIF keeps index 255 for "unchanged since the last frame".
  static constexpr int kMaxColours = 255;
  /// Up to `size` (2..255) colours for the pixels of `samples`.
  static Palette for_images(std::span<const Image> samples, int size);

  explicit Palette(std::vector<Colour> colours);
  const std::vector<Colour>& colours() const { return colours_; }
  /// Index of the nearest colour (squared RGB distance, ties to the lower index); remembered per
  /// exact colour, so a frame costs one table look-up per pixel.
  std::uint8_t index_of(Colour c);
  /// Indices of every pixel of `image`, top row first.
  void map(const Image& image, std::vector<std::uint8_t>& out);

 private:
  std::uint8_t nearest(Colour c) const;
  std::vector<Colour> colours_;
  std::vector<std::uint8_t> cache_;  ///< 2^24 entries (16 MB), index + 1; 0 = not yet known
};

}  // namespace swarmbox::render
