// A file written in place of `path` only when complete: the writer fills temporary(), a hidden
// name in the same folder (so the final rename is atomic), and commit() renames it. Dropped
// without commit(), the temporary is removed: a failed or interrupted write never leaves a
// half-written file under the real name.
#pragma once

#include <string>

namespace swarmbox::render {

class OutputFile {
 public:
  /// Throws RenderError when the folder of `path` does not exist.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temporary() const { return temporary_; }
  /// Renames the temporary onto path(); throws RenderError if it cannot.
  void commit();

 private:
  std::string path_;
  std::string temporary_;
  bool committed_ = false;
};

/// Writes `bytes` to `path` through an OutputFile.
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace swarmbox::render
