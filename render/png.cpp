#include "render/png.hpp"

#include <png.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "render/render_error.hpp"
#include "sim/base/atomic_file.hpp"
#include "sim/base/errors.hpp"

namespace swarmbox::render {

namespace {

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<std::size_t>(size));
}

void store(std::string_view bytes, const std::string& path) {
  try {
    write_file_atomically(path, bytes);
  } catch (const RuntimeFailure& failure) {
    throw RenderError(failure.what());  // the same message; a renderer's failure to the caller
  }
}

}  // namespace

ImageFormat image_format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::jpeg;
  throw InputError(
      path + ": " +
      (ext.empty() ? std::string("no file extension") : "unknown image format '" + ext + "'") +
      "; name the image .png or .jpg (.jpeg)");
}

void write_png(const Image& image, const std::string& path) {
  // libpng's simplified API, its defaults (zlib level 6, a filter chosen per row): 2.3-2.5x
  // faster than stb_image_write's encoder on the sweep's plots, files 17-34 % smaller
  // (docs/performance.md). Same pixels; it reports errors in `png.message` (no setjmp here).
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(std::max(0, image.width));
  png.height = static_cast<png_uint_32>(std::max(0, image.height));
  png.format = PNG_FORMAT_RGB;
  const auto fail = [&](const std::string& why) {
    return RenderError("render: cannot encode " + path + " as PNG (" + std::to_string(image.width) +
                       " x " + std::to_string(image.height) + " px" +
                       (why.empty() ? std::string() : ": " + why) + ")");
  };
  const std::size_t pixels = static_cast<std::size_t>(png.width) * png.height * 3;
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != pixels) throw fail("");
  // The largest PNG these pixels can make: one pass, no size-finding write first.
  std::vector<unsigned char> bytes(PNG_IMAGE_PNG_SIZE_MAX(png));
  png_alloc_size_t size = bytes.size();
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(),
                                 static_cast<png_int_32>(image.width) * 3, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw fail(why);
  }
  store(std::string_view(reinterpret_cast<const char*>(bytes.data()), size), path);
}

void write_jpeg(const Image& image, const std::string& path) {
  std::string bytes;
  // Quality 92: stb writes 4:4:4 above 90, so thin coloured lines keep their colour.
  if (!stbi_write_jpg_to_func(append_bytes, &bytes, image.width, image.height, 3, image.rgb.data(),
                              92))
    throw RenderError("render: cannot encode " + path + " as JPEG (" + std::to_string(image.width) +
                      " x " + std::to_string(image.height) + " px)");
  store(bytes, path);
}

void write_image(const Image& image, const std::string& path) {
  if (image_format_of(path) == ImageFormat::jpeg)
    write_jpeg(image, path);
  else
    write_png(image, path);
}

Image read_png(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (pixels == nullptr)
    throw RenderError("render: cannot read image " + path + ": " + stbi_failure_reason());
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 3);
  stbi_image_free(pixels);
  return image;
}

}  // namespace swarmbox::render
