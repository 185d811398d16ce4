#include "render/png.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <string>

#include "render/render_error.hpp"
#include "sim/base/atomic_file.hpp"

namespace swarmbox::render {

void write_png(const Image& image, const std::string& path) {
  std::string bytes;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(),
                              image.width * 3))
    throw RenderError("render: cannot encode " + path + " as PNG (" + std::to_string(image.width) +
                      " x " + std::to_string(image.height) + " px)");
  try {
    write_file_atomically(path, bytes);
  } catch (const RuntimeFailure& failure) {
    throw RenderError(failure.what());  // the same message; a renderer's failure to the caller
  }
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
