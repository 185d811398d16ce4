// A fresh, empty folder for a test, removed again when it goes: named by a label, the process
// and a counter, so tests that ctest runs at the same time (each in a process of its own) never
// share one.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace swarmbox::test {

class TempFolder {
 public:
  explicit TempFolder(const std::string& label) {
    path_ = std::filesystem::temp_directory_path() /
            ("swarmbox_" + label + "_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter()++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path_;
};

}  // namespace swarmbox::test
