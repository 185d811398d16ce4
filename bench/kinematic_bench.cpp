// Kinematic backend throughput: robot-steps per second of the whole step (sense, control,
// act, physics, record) for 4 to 10,000 robots on a ring and on k-nearest (k = 4), and the
// wall time of the paper's Fig. 3 run. Each figure is the median of `--repeats` runs, with the
// spread printed so noise is visible. `--robots N` measures that size only; `--cpu` divides by
// the process's CPU time instead of wall time (steadier on a machine shared with other work);
// `--integrator NAME` sets kinematic.integrator (auto, adaptive, rk4, hold; default auto).
// Usage: swarmbox_kinematic_bench [--repeats N] [--quick] [--robots N] [--cpu] [--integrator NAME]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
#include <string_view>
#include <vector>

#include "sim/base/random.hpp"
#include "sim/run/simulation.hpp"

using namespace swarmbox;

namespace {

Scenario swarm(int n, GraphKind graph, double duration) {
  Scenario s;
  s.name = "bench";
  s.physics = Physics::kinematic;
  s.dt = 0.01;
  s.duration = duration;
  s.record.every = 0.1;
  s.graph.kind = graph;
  s.graph.k = 4;
  s.controller.set_law("formation");
  s.controller.c = 4.0;  // 2 m spacing
  // Random disk with about 4 m^2 per robot.
  const double radius = std::sqrt(4.0 * n / std::numbers::pi);
  for (int i = 0; i < n; ++i) {
    const double r = radius * std::sqrt(random_uniform(1, i, RandomPurpose::layout, 0));
    const double a = 2 * std::numbers::pi * random_uniform(1, i, RandomPurpose::layout, 1);
    const double heading = 2 * std::numbers::pi * random_uniform(1, i, RandomPurpose::layout, 2);
    s.poses.push_back({r * std::cos(a), r * std::sin(a), heading});
  }
  return s;
}

Scenario fig3() {
  Scenario s;
  s.name = "fig3";
  s.physics = Physics::kinematic;
  s.duration = 40.0;
  s.dt = 0.01;
  constexpr double pi = std::numbers::pi;
  s.poses = {{-10, 12, pi / 4}, {12, -12, -pi / 2}, {10, 8, 2 * pi / 3}, {-1, -15, pi}};
  s.graph.kind = GraphKind::ring;
  s.controller.set_law("formation_travel");
  s.controller.c = 8.0;
  s.controller.parameters.set("u_d", 0.5);
  s.controller.parameters.set("theta_d", pi / 4);
  return s;
}

struct Stats {
  double median, low, high;
};

double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

template <class F>
Stats measure(int repeats, F&& f) {
  std::vector<double> values;
  for (int r = 0; r < repeats; ++r) values.push_back(f());
  std::sort(values.begin(), values.end());
  return {values[values.size() / 2], values.front(), values.back()};
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  bool quick = false;
  bool cpu = false;
  int only = 0;  // 0 = every size
  KinematicIntegrator integrator = KinematicIntegrator::automatic;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--repeats") && a + 1 < argc) repeats = std::atoi(argv[++a]);
    if (!std::strcmp(argv[a], "--robots") && a + 1 < argc) only = std::atoi(argv[++a]);
    if (!std::strcmp(argv[a], "--quick")) quick = true;
    if (!std::strcmp(argv[a], "--cpu")) cpu = true;
    if (!std::strcmp(argv[a], "--integrator") && a + 1 < argc) {
      const std::string_view name = argv[++a];
      bool known = false;
      for (KinematicIntegrator value :
           {KinematicIntegrator::automatic, KinematicIntegrator::adaptive, KinematicIntegrator::rk4,
            KinematicIntegrator::hold})
        if (name == to_string(value)) {
          integrator = value;
          known = true;
        }
      if (!known) {
        std::fprintf(stderr, "--integrator: expected auto, adaptive, rk4 or hold, got \"%s\"\n",
                     argv[a]);
        return 2;
      }
    }
  }
  std::printf(
      "kinematic backend (integrator %s), formation law (9), dt = 0.01 s, median of %d "
      "[min..max], %s\n",
      to_string(integrator), repeats, cpu ? "per CPU second" : "per wall second");
  std::printf("%8s %-10s %14s %24s\n", "robots", "graph", "M robot-steps/s", "spread");
  for (GraphKind graph : {GraphKind::ring, GraphKind::k_nearest}) {
    for (int n : {4, 100, 1000, 10000}) {
      if (only > 0 && n != only) continue;
      // About 2e6 robot-steps per measurement (fewer with --quick), at least 10 steps.
      const double steps = std::max(10.0, (quick ? 2e5 : 2e6) / n);
      Scenario s = swarm(n, graph, steps * 0.01);
      s.kinematic.integrator = integrator;
      const Stats rate = measure(repeats, [&] {
        const double start = cpu_seconds();
        const RunResult r = run_scenario(s);
        const double seconds = cpu ? cpu_seconds() - start : r.wall_seconds;
        return static_cast<double>(r.steps) * n / seconds / 1e6;
      });
      std::printf("%8d %-10s %14.3f %12.3f..%.3f\n", n, to_string(graph), rate.median, rate.low,
                  rate.high);
    }
  }
  if (only > 0) return 0;
  Scenario paper = fig3();
  paper.kinematic.integrator = integrator;
  const Stats wall = measure(repeats * 2, [&] { return run_scenario(paper).wall_seconds * 1e3; });
  std::printf("paper fig3 (4 robots, 40 s simulated): %.2f ms wall [%.2f..%.2f]\n", wall.median,
              wall.low, wall.high);
}
