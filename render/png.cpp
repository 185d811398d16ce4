#include "render/png.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "render/render_error.hpp"

namespace swarmbox::render {

void write_png(const Image& image, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder))
    throw RenderError("render: cannot write " + path + ": folder " + folder.string() +
                      " does not exist");
  // A hidden name next to the target (same file system, so the rename is atomic).
  std::string temporary_name = ".";
  temporary_name.append(target.filename().string()).append(".tmp");
  temporary_name.append(std::to_string(::getpid()));
  const fs::path temporary = folder / temporary_name;
  if (!stbi_write_png(temporary.c_str(), image.width, image.height, 3, image.rgb.data(),
                      image.width * 3)) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw RenderError("render: cannot write " + path + " (is " + folder.string() +
                      " writable, is the disk full?)");
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw RenderError("render: cannot write " + path + ": " + error.message());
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
