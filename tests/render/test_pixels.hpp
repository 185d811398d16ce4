// Pixel helpers shared by the renderer's image tests.
#pragma once

#include <cmath>
#include <cstdlib>

#include "render/colour.hpp"
#include "render/geometry.hpp"
#include "render/image.hpp"

namespace swarmbox::render {

/// Summed absolute RGB difference of two colours (0 = equal, 765 = black vs white).
inline int distance(Colour a, Colour b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

/// The pixel under an image position (px, not world coordinates).
inline Colour pixel_at(const Image& image, Point px) {
  return image.at(static_cast<int>(std::floor(px.x)), static_cast<int>(std::floor(px.y)));
}

}  // namespace swarmbox::render
