// One writer per output folder: `run`, `sweep` and `sweep --merge` hold a FolderLock on the
// folder they write for as long as they write it, so a second swarmbox aimed at the same folder
// is refused up front instead of overwriting files under the first one.
#pragma once

#include <string>

namespace swarmbox {

/// An exclusive flock(2) on DIR/.swarmbox.lock, which holds the holder's pid while it is held
/// and is removed again when the lock is released (so a finished folder holds no lock file). The
/// kernel drops the lock when the process dies, however it dies (kill -9 included): a stale lock
/// file never blocks anyone. Creates DIR if missing, and removes it again on release if it is
/// still empty then (a command refused or failed before writing leaves no empty folder).
class FolderLock {
 public:
  /// Takes the lock or throws: InputError("DIR: in use by another swarmbox (pid N) ...") when
  /// another process holds it (exit code 2: the command was refused before doing anything), and
  /// RuntimeFailure naming the file and the OS reason when the folder or the lock file cannot be
  /// created.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// The lock file's name inside the folder.
  static constexpr const char* kFileName = ".swarmbox.lock";

 private:
  void remove_folder_if_made_and_empty() const;

  std::string dir_;
  std::string path_;
  bool created_ = false;  ///< DIR did not exist before
  int fd_ = -1;
};

}  // namespace swarmbox
