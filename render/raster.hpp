// Draw list -> pixels: tessellate every shape, fill the triangles with OffscreenGl at
// `supersample` times the output size, box-filter down (anti-aliasing), then blend the labels.
#pragma once

#include "render/draw_list.hpp"
#include "render/font.hpp"
#include "render/image.hpp"

namespace swarmbox::render {

/// The supersampling factor actually used: `requested`, lowered until the off-screen buffer
/// fits the GL size limit and a memory budget (at least 1).
int effective_supersample(int width, int height, int requested);

Image rasterize(const DrawList& list, const Font& font, int supersample);

}  // namespace swarmbox::render
