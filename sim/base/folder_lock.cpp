#include "sim/base/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "sim/base/atomic_file.hpp"
#include "sim/base/errors.hpp"

namespace swarmbox {

namespace {

/// The pid the holder wrote into the lock file, or "unknown" (it may not have written it yet).
std::string holder_pid(int fd) {
  char text[32] = {};
  const ssize_t got = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid;
  for (ssize_t i = 0; i < got && text[i] >= '0' && text[i] <= '9'; ++i) pid += text[i];
  return pid.empty() ? "unknown" : pid;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir)
    : dir_(dir), path_((std::filesystem::path(dir) / kFileName).string()) {
  std::error_code error;
  created_ = !std::filesystem::exists(dir, error);
  create_output_folder(dir);
  // The holder removes the file when it lets go, so a lock taken on a file that has meanwhile
  // been removed (or replaced) is no lock: take it again on the file now at the path.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) {
      const int reason = errno;
      remove_folder_if_made_and_empty();
      throw RuntimeFailure("cannot create lock file " + path_ + ": " + std::strerror(reason));
    }
    int result;
    do {
      result = ::flock(fd, LOCK_EX | LOCK_NB);
    } while (result != 0 && errno == EINTR);
    if (result != 0) {
      const int reason = errno;
      if (reason == EWOULDBLOCK) {  // the folder is the holder's: leave it be
        const std::string pid = holder_pid(fd);
        ::close(fd);
        throw InputError(dir + ": in use by another swarmbox (pid " + pid +
                         "); wait for it to finish, or choose another output folder");
      }
      ::close(fd);
      ::unlink(path_.c_str());
      remove_folder_if_made_and_empty();
      throw RuntimeFailure("cannot lock " + path_ + ": " + std::strerror(reason));
    }
    struct stat held {};
    struct stat named {};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
      // The pid only serves the message of a refused second writer: not worth failing over.
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) == 0) {
        const ssize_t written = ::pwrite(fd, pid.data(), pid.size(), 0);
        (void)written;
      }
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw RuntimeFailure("cannot lock " + path_ + ": it keeps being replaced");
}

FolderLock::~FolderLock() {
  ::unlink(path_.c_str());  // before letting go, so that a waiting writer retries on a new file
  ::close(fd_);
  remove_folder_if_made_and_empty();
}

void FolderLock::remove_folder_if_made_and_empty() const {
  std::error_code ignored;
  if (created_ && std::filesystem::is_empty(dir_, ignored)) std::filesystem::remove(dir_, ignored);
}

}  // namespace swarmbox
