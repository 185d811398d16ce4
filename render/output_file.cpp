#include "render/output_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "render/render_error.hpp"

namespace swarmbox::render {

namespace fs = std::filesystem;

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  const fs::path target(path_);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder))
    throw RenderError("render: cannot write " + path_ + ": folder " + folder.string() +
                      " does not exist");
  // (Appended piecewise: GCC 12 warns falsely about "." + std::string.)
  std::string name = ".";
  name.append(target.filename().string()).append(".tmp").append(std::to_string(::getpid()));
  temporary_ = (folder / name).string();
}

OutputFile::~OutputFile() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void OutputFile::commit() {
  std::error_code error;
  fs::rename(temporary_, path_, error);
  if (error) throw RenderError("render: cannot write " + path_ + ": " + error.message());
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  OutputFile file(path);
  std::FILE* out = std::fopen(file.temporary().c_str(), "wb");
  if (out == nullptr)
    throw RenderError("render: cannot write " + path + " (is its folder writable?)");
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  if (std::fclose(out) != 0 || !written)
    throw RenderError("render: cannot write " + path + " (is the disk full?)");
  file.commit();
}

}  // namespace swarmbox::render
