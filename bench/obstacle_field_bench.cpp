// Obstacle-field generation time (obstacles: - generate, sim/scenario/obstacle_field.hpp): a
// sweep loads its scenario once per run, so the expansion must stay far below a run's time.
// Measures generate_obstacle_field alone and the whole load of a scenario text, for fields of
// 4, 100 and 1000 obstacles around 12 robots, and a request that cannot be met (the give-up
// path). Each figure is the median over `--repeats` seeds (each seed another field).
// Usage: swarmbox_obstacle_field_bench [--repeats N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sim/base/errors.hpp"
#include "sim/scenario/obstacle_field.hpp"
#include "sim/scenario/scenario_geometry.hpp"
#include "sim/scenario/scenario_yaml.hpp"

using namespace swarmbox;

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

template <class F>
double milliseconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string scenario_text(int count, double side) {
  return "physics: kinematic\nrobots:\n  generate: {count: 12, layout: circle, radius: 3.9}\n"
         "obstacles:\n  - generate: {count: " +
         std::to_string(count) + ", region: [6, -" + std::to_string(side / 2) + ", " +
         std::to_string(6 + side) + ", " + std::to_string(side / 2) + "]}\n";
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 21;
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--repeats") == 0 && k + 1 < argc) repeats = std::atoi(argv[++k]);
  repeats = std::max(repeats, 1);
  std::printf("%-34s %10s %10s\n", "field", "generate", "load");
  // Region sides give about 6 m^2 per obstacle (a dense course).
  const struct {
    int count;
    double side;
  } cases[] = {{4, 8}, {100, 25}, {1000, 78}};
  for (const auto& c : cases) {
    ObstacleFieldSpec spec;
    spec.count = c.count;
    spec.region_min = Eigen::Vector2d(6, -c.side / 2);
    spec.region_max = Eigen::Vector2d(6 + c.side, c.side / 2);
    std::vector<ConvexPiece> robots;
    for (const Pose& pose : {Pose{0, 0, 0}, Pose{2, 0, 0}, Pose{0, 2, 0}, Pose{2, 2, 0}})
      robots.push_back(robot_footprint(RobotModel{}, pose));
    std::vector<double> generate, load;
    const std::string text = scenario_text(c.count, c.side);
    for (int r = 0; r < repeats; ++r) {
      const auto seed = static_cast<std::uint64_t>(r + 1);
      generate.push_back(milliseconds([&] {
        const auto field = generate_obstacle_field(spec, {}, robots, ArenaSpec{}, seed);
        if (static_cast<int>(field.size()) != c.count) std::abort();
      }));
      load.push_back(milliseconds([&] {
        const Scenario s = load_scenario_text(text, "bench.yaml", {{"seed", std::to_string(seed)}});
        if (static_cast<int>(s.obstacles.size()) != c.count) std::abort();
      }));
    }
    std::printf("%5d obstacles in %4.0f m x %2.0f m      %8.3f ms %8.3f ms\n", c.count, c.side,
                c.side, median(generate), median(load));
  }
  // The give-up path: 40 obstacles in 3 m x 3 m.
  std::vector<double> fail;
  for (int r = 0; r < repeats; ++r) {
    fail.push_back(milliseconds([&] {
      try {
        load_scenario_text(scenario_text(40, 3), "bench.yaml", {{"seed", std::to_string(r + 1)}});
        std::abort();
      } catch (const InputError&) {
      }
    }));
  }
  std::printf("%-34s %10s %8.3f ms\n", "40 obstacles in 3 m x 3 m (error)", "", median(fail));
  return 0;
}
