// PNG files via stb_image_write / stb_image (both compiled into Debian's libstb.so).
#pragma once

#include <string>

#include "render/image.hpp"

namespace swarmbox::render {

/// Encodes the PNG in memory and writes `path` atomically (write_file_atomically), so a failure
/// never leaves a half-written PNG behind; throws RenderError naming the file and the reason.
void write_png(const Image& image, const std::string& path);

/// Reads a PNG (or any format stb_image knows) as RGB. Throws RenderError naming the file.
Image read_png(const std::string& path);

}  // namespace swarmbox::render
