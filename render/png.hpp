// PNG files via stb_image_write / stb_image (both compiled into Debian's libstb.so).
#pragma once

#include <string>

#include "render/image.hpp"

namespace swarmbox::render {

/// Writes `path` through a temporary file in the same folder and a rename, so a failure never
/// leaves a half-written PNG behind. Throws RenderError naming the file.
void write_png(const Image& image, const std::string& path);

/// Reads a PNG (or any format stb_image knows) as RGB. Throws RenderError naming the file.
Image read_png(const std::string& path);

}  // namespace swarmbox::render
