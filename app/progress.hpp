// A one-line progress bar on stderr, drawn only when stderr is a terminal and not under -q.
#pragma once

#include <chrono>
#include <string>

namespace swarmbox::app {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool quiet);
  ~ProgressBar();
  /// fraction in [0, 1]; `detail` is appended (e.g. "3 failed"). Redraws at most 10 times/s.
  void update(double fraction, const std::string& detail = "");
  /// Clears the line.
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace swarmbox::app
