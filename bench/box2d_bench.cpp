// Throughput of the box2d backend and the RaySensor, in robot-steps per second, for 100, 1,000
// and 10,000 robots among a field of obstacles inside an arena (dt = 0.01 s, one core unless
// said otherwise). Measured, never asserted. Usage: swarmbox_box2d_bench [scale [robots...]],
// where scale multiplies the number of timed steps (default 1) and robots are the sizes
// (default 100 1000 10000).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <numbers>
#include <vector>

#include "sim/base/random.hpp"
#include "sim/physics/box2d/box2d_backend.hpp"
#include "sim/physics/box2d/box2d_convert.hpp"
#include "sim/run/simulation.hpp"
#include "sim/sensing/ray_sensor.hpp"

namespace swarmbox {
namespace {

constexpr double kDt = 0.01;  // s

/// Robots on a jittered 1.5 m grid filling a disk around the origin, an obstacle (circle, box or
/// polygon, <= 1 m across) at every fifth grid node in both directions, an arena around it all.
Scenario field(int robots) {
  Scenario scenario;
  scenario.seed = 7;
  scenario.sensor.rays = 36;
  scenario.sensor.range = 3.0;
  const double spacing = 1.5;
  // Enough rings of cells for the robots plus the obstacle cells and their neighbours (~36 %).
  const int half = static_cast<int>(std::ceil(std::sqrt(robots * 1.6 / std::numbers::pi))) + 2;
  struct Cell {
    int i, j;
    double r;
  };
  std::vector<Cell> cells;
  for (int i = -half; i <= half; ++i)
    for (int j = -half; j <= half; ++j) cells.push_back({i, j, std::hypot(i, j)});
  std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    return a.r != b.r ? a.r < b.r : (a.i != b.i ? a.i < b.i : a.j < b.j);
  });
  auto obstacle_node = [](int i, int j) {
    return ((i % 5) + 5) % 5 == 2 && ((j % 5) + 5) % 5 == 2;
  };
  auto near_obstacle = [&](int i, int j) {
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        if (obstacle_node(i + di, j + dj)) return true;
    return false;
  };
  double extent = 0.0;
  std::uint64_t counter = 0;
  auto uniform = [&] { return random_uniform(scenario.seed, 0, RandomPurpose::layout, counter++); };
  for (const Cell& cell : cells) {
    if (scenario.robot_count() >= robots) break;
    const double x = spacing * cell.i, y = spacing * cell.j;
    if (obstacle_node(cell.i, cell.j)) {
      Obstacle obstacle;
      obstacle.center = {x, y};
      switch (scenario.obstacles.size() % 3) {
        case 0:
          obstacle.shape = ObstacleShape::circle;
          obstacle.radius = 0.5;
          break;
        case 1:
          obstacle.shape = ObstacleShape::box;
          obstacle.size = {0.9, 0.6};
          obstacle.angle = 3.0 * uniform();
          break;
        default:
          obstacle.shape = ObstacleShape::polygon;
          for (int k = 0; k < 6; ++k) {
            const double a = 2 * std::numbers::pi * k / 6 + uniform();
            obstacle.vertices.push_back({x + 0.5 * std::cos(a), y + 0.5 * std::sin(a)});
          }
      }
      scenario.obstacles.push_back(obstacle);
      continue;
    }
    if (near_obstacle(cell.i, cell.j)) continue;
    scenario.poses.push_back({x + 0.2 * (uniform() - 0.5), y + 0.2 * (uniform() - 0.5),
                              2 * std::numbers::pi * uniform()});
    extent = std::max({extent, std::abs(x), std::abs(y)});
  }
  scenario.arena.enabled = true;
  scenario.arena.min = {-extent - 2.0, -extent - 2.0};
  scenario.arena.max = {extent + 2.0, extent + 2.0};
  return scenario;
}

/// The machine is shared, so single-threaded work is timed in CPU seconds of this process
/// (what the work costs, however busy the machine); the 2-thread scan also in wall seconds.
double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Seconds per call of `work`, over `steps` calls after a few untimed ones.
double seconds_per_step(int steps, const std::function<void()>& work,
                        double (*clock)() = cpu_seconds) {
  for (int s = 0; s < 5; ++s) work();
  const double start = clock();
  for (int s = 0; s < steps; ++s) work();
  return (clock() - start) / steps;
}

class NoLoop : public ClosedLoop {
 public:
  void commands(std::span<const RobotState>, std::span<UnicycleCommand>) const override {}
};
NoLoop no_loop;  // the box2d backend never calls the loop: commands are held for the period

void run(int robots, double scale) {
  const Scenario scenario = field(robots);
  const int n = scenario.robot_count();
  const int steps = static_cast<int>(scale * std::max(100.0, 2e5 / n));
  // Wandering commands: each robot its own speed and turn rate, so robots meet and collide.
  std::vector<UnicycleCommand> commands;
  for (int i = 0; i < n; ++i)
    commands.push_back({0.3 + 0.4 * random_uniform(1, i, RandomPurpose::layout, 1),
                        random_uniform(1, i, RandomPurpose::layout, 2) - 0.5});

  // 1. Bare b2World::Step over the same bodies, moving at the same speeds, no wheels.
  Box2dWorld bare(scenario);
  for (int i = 0; i < n; ++i) {
    b2Body* body = bare.robot(i);
    const double a = static_cast<double>(body->GetAngle());
    body->SetLinearVelocity(to_b2(commands[i].u * Eigen::Vector2d(std::cos(a), std::sin(a))));
    body->SetAngularVelocity(static_cast<float>(commands[i].omega));
  }
  const double bare_step = seconds_per_step(steps, [&] { bare.step(kDt); });

  // 2. The backend: DiffDrive traction, world step, grip.
  Box2dBackend backend(scenario);
  const double advance = seconds_per_step(steps, [&] { backend.advance(kDt, commands, no_loop); });

  // 3. The sensor on the backend's states, 36 rays, on 1 and 2 threads.
  RaySensor sensor(scenario);
  std::vector<ObstacleReading> readings(static_cast<std::size_t>(n));
  std::int64_t step = 0;
  sensor.set_thread_count(1);
  const double scan1 =
      seconds_per_step(steps, [&] { sensor.scan(backend.states(), step++, readings); });
  const double scan1_wall = seconds_per_step(
      steps, [&] { sensor.scan(backend.states(), step++, readings); }, wall_seconds);
  sensor.set_thread_count(2);
  const double scan2_wall = seconds_per_step(
      steps, [&] { sensor.scan(backend.states(), step++, readings); }, wall_seconds);
  int detected = 0;
  for (const auto& reading : readings) detected += reading.detected;

  // 4. The whole step (sense, control, act, physics, record) through run_scenario: k-nearest
  // (k = 4) formation law at the grid spacing, 36-ray sensor, avoidance on.
  Scenario whole = scenario;
  whole.physics = Physics::box2d;
  whole.graph.kind = GraphKind::k_nearest;
  whole.graph.k = 4;
  whole.controller.set_law("formation");
  whole.controller.c = 1.5 * 1.5;
  whole.avoidance.enabled = true;
  whole.avoidance.r_detection = 1.0;
  whole.sensor.rays = 36;
  whole.sensor.range = 2.0;
  whole.dt = kDt;
  whole.duration = steps * kDt;
  whole.record.every = 0.1;
  // On the run's default 2 threads (the scan, the graph and the law split over both cores):
  // its CPU time (both threads) and its wall time beside the bare step's wall time.
  const double bare_wall = seconds_per_step(
      steps, [&] { bare.step(kDt); }, wall_seconds);
  const double whole_start = cpu_seconds(), whole_wall_start = wall_seconds();
  RunOptions options;
  options.profile = true;
  const RunResult whole_run = run_scenario(whole, options);
  const double whole_step = (cpu_seconds() - whole_start) / static_cast<double>(whole_run.steps);
  const double whole_wall =
      (wall_seconds() - whole_wall_start) / static_cast<double>(whole_run.steps);
  const StageTimes& p = whole_run.profile->cpu;

  auto rate = [&](double seconds) { return n / seconds / 1e6; };
  std::printf(
      "%6d robots | whole step (k-nearest formation law + 36-ray sensor + avoidance, 2 threads): "
      "wall %5.2f M robot-steps/s = %.2fx the bare Step's wall (%5.2f M); CPU %5.2f M = %.2fx | "
      "stages (CPU) sense %.0f %%, control %.0f %%, act %.0f %%, physics %.0f %%, record %.0f %%\n",
      n, rate(whole_wall), whole_wall / bare_wall, rate(bare_wall), rate(whole_step),
      whole_step / bare_step, 100 * p.sense / p.total(), 100 * p.control / p.total(),
      100 * p.act / p.total(), 100 * p.physics / p.total(), 100 * p.record / p.total());
  std::printf(
      "%6d robots %4zu obstacles %5d steps | CPU: bare Step %5.2f, advance %5.2f, scan36 %5.2f, "
      "advance+scan %5.2f | wall: scan36 1 thread %5.2f, 2 threads %5.2f  [M robot-steps/s] | "
      "%3.0f %% see an obstacle | contacts r-r %lld r-o %lld\n",
      n, scenario.obstacles.size(), steps, rate(bare_step), rate(advance), rate(scan1),
      rate(advance + scan1), rate(scan1_wall), rate(scan2_wall), 100.0 * detected / n,
      static_cast<long long>(backend.counters().robot_contacts),
      static_cast<long long>(backend.counters().obstacle_contacts));
}

}  // namespace
}  // namespace swarmbox

// swarmbox_box2d_bench [SCALE [ROBOTS...]]: SCALE multiplies the steps timed; ROBOTS the team
// sizes (default 100 1000 10000 100000).
namespace {

/// argv[a] as a number > 0 (whole for a team size), or a usage message and exit 2.
double positive_argument(const char* text, bool whole) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(value > 0.0) || (whole && value != std::floor(value))) {
    std::fprintf(stderr,
                 "swarmbox_box2d_bench: '%s' is not a %s; usage: swarmbox_box2d_bench "
                 "[SCALE > 0 [ROBOTS...]]\n",
                 text, whole ? "team size (a whole number > 0)" : "scale (a number > 0)");
    std::exit(2);
  }
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  const double scale = argc > 1 ? positive_argument(argv[1], false) : 1.0;
  std::vector<int> sizes;
  for (int a = 2; a < argc; ++a)
    sizes.push_back(static_cast<int>(positive_argument(argv[a], true)));
  if (sizes.empty()) sizes = {100, 1000, 10000, 100000};
  for (int robots : sizes) swarmbox::run(robots, scale);
  return 0;
}
