// The one progress bar of the CLI (run: simulated time; sweep: runs done): a line on stderr,
// drawn only when stderr is a terminal and not under -q.
#pragma once

#include <chrono>
#include <string>

namespace swarmbox::app {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool quiet);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// fraction in [0, 1]; `detail` is appended (e.g. "3/12 runs, 1 failed"). Redraws at most 10
  /// times a second, and always at 1.
  void update(double fraction, const std::string& detail = "");
  /// The work up to `fraction` was done before this bar started (a resumed sweep's runs): the ETA
  /// counts only the pace of what is done from here on.
  void count_from(double fraction) { counted_from_ = fraction; }
  /// Clears the line.
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  double counted_from_ = 0.0;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace swarmbox::app
