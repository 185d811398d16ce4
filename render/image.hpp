// An 8-bit RGB image, top row first: what the rasteriser produces and the PNG writer stores.
#pragma once

#include <cstdint>
#include <vector>

#include "render/colour.hpp"

namespace swarmbox::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3

  Image() = default;
  Image(int w, int h, Colour fill) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
    for (std::size_t k = 0; k < rgb.size(); k += 3) {
      rgb[k] = fill.r;
      rgb[k + 1] = fill.g;
      rgb[k + 2] = fill.b;
    }
  }
  Colour at(int x, int y) const {
    const std::size_t k = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
  /// Covers pixel (x, y) with `colour` at opacity alpha / 255; outside the image is ignored.
  void blend(int x, int y, Colour colour, int alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height || alpha <= 0) return;
    const std::size_t k = (static_cast<std::size_t>(y) * width + x) * 3;
    const auto over = [alpha](std::uint8_t dst, std::uint8_t src) {
      return static_cast<std::uint8_t>((dst * (255 - alpha) + src * alpha + 127) / 255);
    };
    rgb[k] = over(rgb[k], colour.r);
    rgb[k + 1] = over(rgb[k + 1], colour.g);
    rgb[k + 2] = over(rgb[k + 2], colour.b);
  }
};

}  // namespace swarmbox::render
