// PNG files via libpng (written) and stb_image (read), JPEG files via stb_image_write (stb is
// compiled into Debian's libstb.so).
// A still's file name decides its format: .png or .jpg/.jpeg; any other name is refused.
#pragma once

#include <string>

#include "render/image.hpp"

namespace swarmbox::render {

/// Encodes the PNG in memory and writes `path` atomically (write_file_atomically), so a failure
/// never leaves a half-written PNG behind; throws RenderError naming the file and the reason.
void write_png(const Image& image, const std::string& path);

enum class ImageFormat { png, jpeg };

/// The format `path`'s extension names (case-insensitive .png, .jpg, .jpeg). Throws InputError
/// naming the file and the extensions that work otherwise.
ImageFormat image_format_of(const std::string& path);

/// Baseline JPEG, quality 92 (no chroma subsampling), written atomically like write_png.
void write_jpeg(const Image& image, const std::string& path);

/// write_png or write_jpeg as image_format_of(path) says.
void write_image(const Image& image, const std::string& path);

/// Reads a PNG (or any format stb_image knows) as RGB. Throws RenderError naming the file.
Image read_png(const std::string& path);

}  // namespace swarmbox::render
