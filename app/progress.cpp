#include "app/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace swarmbox::app {

namespace {

/// "42s", "3m07s", "2h05m".
std::string duration_text(double seconds) {
  const long total = std::lround(seconds);
  char buffer[32];
  if (total >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", total / 3600, total / 60 % 60);
  else if (total >= 60)
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", total / 60, total % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lds", total);
  return buffer;
}

}  // namespace

ProgressBar::ProgressBar(std::string label, bool quiet)
    : label_(std::move(label)),
      enabled_(!quiet && isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::seconds(1)) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(double fraction, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int width = 30;
  const int filled = static_cast<int>(std::lround(fraction * width));
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  const double done_here = fraction - counted_from_;
  const std::string eta = done_here > 0.0 && fraction < 1.0
                              ? duration_text(elapsed * (1.0 - fraction) / done_here)
                              : std::string("--");
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  ETA %s%s%s\033[K", label_.c_str(), bar.c_str(),
               100.0 * fraction, eta.c_str(), detail.empty() ? "" : "  ", detail.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\r\033[K");
  drawn_ = false;
}

}  // namespace swarmbox::app
