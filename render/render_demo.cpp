// swarmbox_render_demo OUT_DIR [ROBOTS] [WIDTH HEIGHT]: draws the renderer's figures for a
// synthetic run (unicycles pursuing a travelling square formation past a circular obstacle),
// so the figure style can be looked at without the simulator.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <numbers>
#include <string>

#include "render/png.hpp"
#include "render/render.hpp"

using namespace swarmbox;
using namespace swarmbox::render;

namespace {

Recording synthetic_run(int robots, double duration, double dt, RenderScene& scene) {
  Recording rec;
  rec.robot_count = robots;
  const double pi = std::numbers::pi;
  std::vector<double> x(robots), y(robots), th(robots);
  const double x0[4] = {-10, 12, 10, -1}, y0[4] = {12, -12, 8, -15};
  const double t0[4] = {pi / 4, -pi / 2, 2 * pi / 3, pi};
  for (int i = 0; i < robots; ++i) {
    if (robots == 4) {
      x[i] = x0[i], y[i] = y0[i], th[i] = t0[i];
    } else {
      const double a = 2 * pi * i / robots, r = 8 + 6 * std::sin(7.0 * i);
      x[i] = r * std::cos(a), y[i] = r * std::sin(a), th[i] = std::fmod(1.7 * i, 2 * pi);
    }
  }
  const Point obstacle{9.0, 11.0};
  const double obstacle_r = 1.6;
  scene.obstacles.push_back({RenderObstacle::Kind::circle, obstacle, obstacle_r, {}});
  scene.obstacles.push_back(
      {RenderObstacle::Kind::polygon, {}, 0, {{-6, 9}, {-3, 9}, {-3, 10.5}, {-6, 10.5}}});
  const double heading = pi / 4, speed = 0.5, spacing = std::sqrt(8.0);
  const int steps = static_cast<int>(duration / dt);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    double cx = 0, cy = 0;
    for (int i = 0; i < robots; ++i) cx += x[i] / robots, cy += y[i] / robots;
    double worst = 0;
    for (int i = 0; i < robots; ++i) {
      const int j = (i + 1) % robots;
      worst = std::max(worst, std::abs(std::hypot(x[i] - x[j], y[i] - y[j]) - spacing));
    }
    rec.time.push_back(t);
    rec.formation_error.push_back(worst);
    for (int i = 0; i < robots; ++i) {
      const double a = 2 * pi * i / robots;
      const double ring = spacing / (2 * std::sin(pi / robots));
      const double tx = cx + ring * std::cos(a) + 3 * std::cos(heading);
      const double ty = cy + ring * std::sin(a) + 3 * std::sin(heading);
      double desired = std::atan2(ty - y[i], tx - x[i]);
      const double dist = std::hypot(tx - x[i], ty - y[i]);
      double u = std::min(1.0, 0.3 * dist) + speed * 0.3;
      Mode mode = Mode::formation;
      const double dox = obstacle.x - x[i], doy = obstacle.y - y[i];
      const double d_obs = std::hypot(dox, doy) - obstacle_r;
      const double toward = std::cos(std::atan2(doy, dox) - th[i]);
      if (d_obs < 2.0 && toward > 0) {
        mode = Mode::avoid;
        desired = std::atan2(doy, dox) - pi / 2;
        u = 0.5;
      }
      double err = std::remainder(desired - th[i], 2 * pi);
      const double omega = 2.0 * err;
      rec.samples.push_back({x[i], y[i], th[i], u, omega, mode, u, omega, 0.0});
      x[i] += u * std::cos(th[i]) * dt;
      y[i] += u * std::sin(th[i]) * dt;
      th[i] += omega * dt;
    }
  }
  return rec;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [ROBOTS] [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  try {
    const std::string out = argv[1];
    const int robots = argc > 2 ? std::atoi(argv[2]) : 4;
    RenderOptions options;
    if (argc > 4) options.width = std::atoi(argv[3]), options.height = std::atoi(argv[4]);
    RenderScene scene;
    scene.title = "demo/synthetic \xE2\x80\x94 formation_travel (11), kinematic";
    scene.robot_radius = 0.4;
    scene.tolerance = 0.05 * std::sqrt(8.0);
    scene.heading_reference = std::numbers::pi / 4;
    const Recording rec = synthetic_run(robots, 60.0, 0.05, scene);
    for (std::size_t k = 0; k < rec.formation_error.size(); ++k)
      if (!scene.convergence_time && rec.formation_error[k] < *scene.tolerance) {
        bool stays = true;
        for (std::size_t j = k; j < rec.formation_error.size(); ++j)
          stays = stays && rec.formation_error[j] < *scene.tolerance;
        if (stays) scene.convergence_time = rec.time[k];
      }
    render_trajectory_png(rec, scene, options, out + "/trajectory.png");
    if (const char* crop = std::getenv("SWARMBOX_DEMO_CROP")) {  // "x y w h": a 4x zoom
      int cx = 0, cy = 0, cw = 0, ch = 0;
      if (std::sscanf(crop, "%d %d %d %d", &cx, &cy, &cw, &ch) == 4) {
        const Image full = read_png(out + "/trajectory.png");
        Image zoom(cw * 4, ch * 4, {255, 255, 255});
        for (int y = 0; y < ch * 4; ++y)
          for (int x = 0; x < cw * 4; ++x) {
            const Colour c = full.at(std::min(full.width - 1, cx + x / 4),
                                     std::min(full.height - 1, cy + y / 4));
            zoom.blend(x, y, c, 255);
          }
        write_png(zoom, out + "/crop.png");
      }
    }
    const TimeSeriesFiles files = render_time_series_pngs(rec, scene, options, out);
    for (const std::string& s : files.skipped) std::printf("%s\n", s.c_str());
    std::printf("wrote %s/trajectory.png and %zu time series\n", out.c_str(), files.written.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
