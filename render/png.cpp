#include "render/png.hpp"

#include <png.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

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

namespace {

constexpr std::size_t kTextBytes = 160;  // libpng's messages are short; longer ones are cut

/// Where libpng's callbacks report: the bytes written so far, the first error's text and the
/// last warning's (libpng warns with the reason, then errors with a summary). The texts are
/// fixed buffers: a callback allocates nothing that could throw through libpng's C frames.
struct PngSink {
  std::string bytes;
  char error[kTextBytes] = "";
  char warning[kTextBytes] = "";
};

void copy_text(char (&to)[kTextBytes], png_const_charp text) {
  std::snprintf(to, sizeof to, "%s", text);
}

void sink_bytes(png_structp png, png_bytep data, std::size_t size) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  bool failed = false;
  try {
    sink->bytes.append(reinterpret_cast<const char*>(data), size);
  } catch (...) {
    failed = true;  // png_error below, outside the handler: its longjmp must not leave one open
  }
  if (failed) png_error(png, "out of memory");
}

void sink_flush(png_structp) {}

void sink_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  if (sink->error[0] == '\0') copy_text(sink->error, message != nullptr ? message : "libpng error");
  png_longjmp(png, 1);
}

void sink_warning(png_structp png, png_const_charp message) {
  copy_text(static_cast<PngSink*>(png_get_error_ptr(png))->warning,
            message != nullptr ? message : "");
}

/// Encodes 8-bit RGB rows into `sink`; false (sink->error says why) when libpng fails. Nothing
/// with a destructor is made between the setjmp and the last libpng call, and `png` and `info`
/// are not changed after it, as libpng's error return (a longjmp) requires.
bool encode_png(const unsigned char* rgb, png_uint_32 width, png_uint_32 height, PngSink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, sink_error, sink_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    copy_text(sink->error, "cannot start libpng");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, sink_bytes, sink_flush);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 6);
  // libpng would pick Z_FILTERED for filtered rows: 5 % larger files here.
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  for (png_uint_32 y = 0; y < height; ++y) png_write_row(png, rgb + y * stride);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  // libpng with every row filtered by "up" (the row above) and zlib level 6: on the plots and
  // trajectory maps this draws (mostly flat colour, thin lines) half the time of libpng's
  // per-row filter choice and a few per cent smaller files (docs/performance.md). Same pixels.
  const auto fail = [&](const std::string& why) {
    return RenderError("render: cannot encode " + path + " as PNG (" + std::to_string(image.width) +
                       " x " + std::to_string(image.height) + " px" +
                       (why.empty() ? std::string() : ": " + why) + ")");
  };
  const std::size_t pixels =
      static_cast<std::size_t>(std::max(0, image.width)) * std::max(0, image.height) * 3;
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != pixels) throw fail("");
  PngSink sink;
  sink.bytes.reserve(pixels / 8 + 4096);
  if (!encode_png(image.rgb.data(), static_cast<png_uint_32>(image.width),
                  static_cast<png_uint_32>(image.height), &sink))
    throw fail(std::string(sink.error) +
               (sink.warning[0] != '\0' ? std::string(" (") + sink.warning + ")" : ""));
  store(sink.bytes, path);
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
