// A full disk for a test, even as root: while a FileSizeLimit lives, no file that this process
// (or a child it starts) writes may grow past `bytes`; a write past that fails with EFBIG ("File
// too large") instead of raising SIGXFSZ.
#pragma once

#include <sys/resource.h>

#include <csignal>

namespace swarmbox::test {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);  // an ignored signal stays ignored across exec
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*previous_)(int) = nullptr;
};

}  // namespace swarmbox::test
