// Every file swarmbox writes goes through here, so a failed write is reported the same way
// everywhere: RuntimeFailure("cannot write <file>: <the OS reason>") (exit code 1), and it never
// leaves a half-written file or a temporary file behind.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace swarmbox {

/// Writes `path` whole or not at all: `write` fills a temporary file in the same folder
/// (".<name>.<pid>-<n>.tmp", so two processes or threads never share one), every write, the flush
/// and the close are checked, and the temporary file is renamed over `path`. On any failure,
/// including an exception thrown by `write`, the temporary file is removed; a failure to write is
/// thrown as RuntimeFailure naming `path` and the OS reason. The folder must exist.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

/// The same with the whole contents at hand.
void write_file_atomically(const std::string& path, std::string_view contents);

/// Creates folder `dir` and its missing parents; throws RuntimeFailure("cannot create output
/// folder <dir>: <the OS reason>").
void create_output_folder(const std::string& dir);

/// A file that grows by whole records (results.csv: one line per finished run). Each append is
/// written at the end of the file at once and checked, so a crash or a full disk can leave at
/// most a torn last record, which the readers drop. Throws RuntimeFailure like the above.
class AppendFile {
 public:
  /// Opens `path` for appending, creating it if missing.
  explicit AppendFile(const std::string& path);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void append(std::string_view text);

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace swarmbox
