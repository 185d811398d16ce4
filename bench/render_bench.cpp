// swarmbox_render_bench [ROBOTS] [SECONDS] [OUT.png]: renders a synthetic run of many robots
// (default 10,000 robots, 60 s at 20 samples/s = 1200 samples) and prints where time and
// memory went. Measure peak memory with `/usr/bin/time -v build/bench/swarmbox_render_bench`.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <numbers>
#include <string>

#include "render/gl_context.hpp"
#include "render/render.hpp"

using namespace swarmbox;
using namespace swarmbox::render;

namespace {

/// Peak resident memory so far (VmHWM), MiB; -1 if /proc is not there.
double peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

/// Robots on a square grid (2 m apart), each driving a smooth loop of its own radius and
/// turn rate; every 7th robot spends 10 s of the run in avoidance mode.
Recording synthetic(int robots, double seconds, double sample_period) {
  Recording rec;
  rec.robot_count = robots;
  const int samples = static_cast<int>(std::lround(seconds / sample_period));
  const int side = static_cast<int>(std::ceil(std::sqrt(robots)));
  rec.time.reserve(static_cast<std::size_t>(samples));
  rec.samples.reserve(static_cast<std::size_t>(samples) * robots);
  rec.formation_error.reserve(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double t = k * sample_period;
    rec.time.push_back(t);
    rec.formation_error.push_back(5.0 * std::exp(-t / 8.0) + 1e-3);
    for (int i = 0; i < robots; ++i) {
      const double x0 = 2.0 * (i % side), y0 = 2.0 * (i / side);
      const double rate = 0.05 + 0.1 * ((i * 37) % 11) / 10.0;  // rad/s
      const double radius = 1.0 + 0.3 * ((i * 13) % 7);         // m
      const double phase = 0.7 * i;
      const double a = phase + rate * t;
      const Mode mode = (i % 7 == 0 && t > 20 && t < 30) ? Mode::avoid : Mode::formation;
      rec.samples.push_back({x0 + radius * std::cos(a), y0 + radius * std::sin(a),
                             a + std::numbers::pi / 2, radius * rate, rate, mode, radius * rate,
                             rate, 0.0});
    }
  }
  return rec;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const int robots = argc > 1 ? std::atoi(argv[1]) : 10'000;
    const double seconds = argc > 2 ? std::atof(argv[2]) : 60.0;
    const std::string out = argc > 3 ? argv[3] : "render_bench.png";
    std::printf("GL: %s\n", OffscreenGl(16, 16).renderer().c_str());
    auto start = std::chrono::steady_clock::now();
    const Recording rec = synthetic(robots, seconds, 0.05);
    std::printf("recording: %d robots x %d samples (%.0f MiB of samples), built in %.2f s\n",
                robots, rec.sample_count(),
                rec.samples.size() * sizeof(RobotSample) / (1024.0 * 1024.0), seconds_since(start));
    const double rss_recording = peak_rss_mib();

    RenderScene scene;
    scene.title = "bench/synthetic \xE2\x80\x94 " + std::to_string(robots) + " robots, " +
                  std::to_string(static_cast<int>(seconds)) + " s";
    scene.robot_radius = 0.2;
    scene.obstacles.push_back({RenderObstacle::Kind::circle, {50.0, 50.0}, 6.0, {}});
    start = std::chrono::steady_clock::now();
    render_trajectory_png(rec, scene, {}, out);
    const double render_s = seconds_since(start);
    const double rss_trajectory = peak_rss_mib();
    start = std::chrono::steady_clock::now();
    RenderOptions plots;
    plots.plots = true;
    const TimeSeriesFiles files = render_time_series_pngs(rec, scene, plots, ".");
    const double plots_s = seconds_since(start);
    std::printf("trajectory.png: %.2f s -> %s\n", render_s, out.c_str());
    std::printf("time series (%zu files): %.2f s\n", files.written.size(), plots_s);
    std::printf(
        "peak RSS: %.0f MiB after building the recording, %.0f MiB after trajectory.png, %.0f "
        "MiB at the end\n",
        rss_recording, rss_trajectory, peak_rss_mib());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
