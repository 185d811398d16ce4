#include "tests/fuzz/fuzz_inputs.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "sim/base/csv.hpp"
#include "sim/base/errors.hpp"
#include "sim/recording/recording.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "sim/sweep/sweep.hpp"
#include "sim/sweep/sweep_plan.hpp"
#include "sim/sweep/sweep_results.hpp"

namespace fs = std::filesystem;

namespace swarmbox::fuzz {

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// The small plan the results.csv and sweep.json seeds belong to.
SweepPlan small_plan() {
  SweepRequest request;
  request.scenario = "paper/fig3";
  request.sets = {{"physics", "kinematic"}};
  request.params = {parse_param("controller.c=4,8")};
  request.seeds = 2;
  request.base_seed = 1;
  return make_sweep_plan(request);
}

std::string results_seed(const SweepPlan& plan) {
  std::string text = csv_record(results_header(plan)) + '\n';
  for (const auto& run : plan.runs) {
    Metrics metrics;
    metrics.formation_error = 0.25 * static_cast<double>(run.index);
    metrics.converged = run.index % 2 == 0;
    if (metrics.converged) metrics.convergence_time = 3.5;
    const ResultRow row = run.index == 1 ? error_row(run, "controller.c: \"bad\", value", 0.5)
                                         : ok_row(run, metrics, 0.125);
    text += result_record(row) + '\n';
  }
  return text;
}

std::string trajectory_seed() {
  Recording recording;
  recording.robot_count = 2;
  for (int k = 0; k < 3; ++k) {
    recording.time.push_back(0.05 * k);
    recording.formation_error.push_back(1.0 / (k + 1));
    for (int i = 0; i < 2; ++i) {
      RobotSample s;
      s.x = i + 0.1 * k;
      s.y = -0.5 * i;
      s.theta = 0.3 * k;
      s.u = 0.2;
      s.omega = -0.1;
      s.mode = k == 2 ? Mode::avoid : Mode::formation;
      recording.samples.push_back(s);
    }
  }
  std::ostringstream out;
  write_trajectory_csv(recording, out);
  return out.str();
}

}  // namespace

const char* name_of(Target target) {
  switch (target) {
    case Target::scenario:
      return "scenario";
    case Target::trajectory:
      return "trajectory";
    case Target::results:
      return "results";
    case Target::manifest:
      return "manifest";
  }
  return "?";
}

void run_one(Target target, const std::string& bytes, const std::string& scratch) {
  const fs::path dir(scratch);
  try {
    switch (target) {
      case Target::scenario:
        (void)load_scenario_text(bytes, "fuzz.yaml");
        break;
      case Target::trajectory:
        fs::create_directories(dir);
        write(dir / "trajectory.csv", bytes);
        (void)read_trajectory_csv((dir / "trajectory.csv").string());
        break;
      case Target::results:
      case Target::manifest: {
        static const SweepPlan plan = small_plan();
        fs::remove_all(dir);
        fs::create_directories(dir / "shard");
        const bool results = target == Target::results;
        write(dir / "shard" / "sweep.json", results ? sweep_json(plan, std::nullopt) : bytes);
        write(dir / "shard" / "results.csv", results ? bytes : results_seed(plan));
        (void)merge_sweeps({(dir / "shard").string()}, (dir / "merged").string());
        break;
      }
    }
  } catch (const InputError&) {
    // Refused with a message: what bad input must get.
  }
}

std::vector<std::string> seeds(Target target) {
  std::vector<std::string> found;
  const fs::path corpus = fs::path(SWARMBOX_SOURCE_DIR) / "tests/fuzz/corpus" / name_of(target);
  std::error_code error;
  if (fs::is_directory(corpus, error))
    for (const auto& entry : fs::directory_iterator(corpus)) {
      std::ifstream in(entry.path(), std::ios::binary);
      found.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  if (target == Target::scenario)
    for (const auto& entry : fs::recursive_directory_iterator(SWARMBOX_SCENARIO_DIR))
      if (entry.path().extension() == ".yaml") {
        std::ifstream in(entry.path(), std::ios::binary);
        found.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      }
  if (target == Target::trajectory) found.push_back(trajectory_seed());
  if (target == Target::results) found.push_back(results_seed(small_plan()));
  if (target == Target::manifest) found.push_back(sweep_json(small_plan(), std::nullopt));
  return found;
}

std::string mutate(const std::string& input, const std::string& other, std::uint64_t random) {
  using namespace std::string_view_literals;
  static const std::string_view kTokens[] = {
      "\"",       ",",    "\n",  "\r\n",       "\r",
      "nan",      "-nan", "inf", "1e308",      "1e999",
      "-1",       "0",    "-0",  "4294967296", "9223372036854775808",
      ":",        "[",    "]",   "{",          "}",
      "- ",       "deg",  "90",  "\0"sv,       "\xc2\x85",
      "\xff\xfe", "&a",   "*a",  "!!binary",   "'",
      "\t",       "#",    "---", "  ",         "1e-320",
      "0x10",     "null", "~",   "\"\"",       ",,,,",
      "ok",       "error"};
  std::mt19937_64 rng(random);
  std::string text = input;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = text.empty() ? 0 : rng() % (text.size() + 1);
    switch (rng() % 7) {
      case 0:  // flip a byte
        if (!text.empty()) text[at % text.size()] ^= static_cast<char>(1u << (rng() % 8));
        break;
      case 1:  // a random byte
        text.insert(at, 1, static_cast<char>(rng() & 0xff));
        break;
      case 2: {  // delete a piece
        const std::size_t n = 1 + rng() % 16;
        if (at < text.size()) text.erase(at, n);
        break;
      }
      case 3: {  // repeat a piece
        const std::size_t n = 1 + rng() % 64;
        if (at < text.size()) text.insert(at, text.substr(at, n));
        break;
      }
      case 4: {  // a token
        const std::size_t k = rng() % std::size(kTokens);
        text.insert(at, kTokens[k]);
        break;
      }
      case 5: {  // splice from another input
        if (other.empty()) break;
        const std::size_t from = rng() % other.size();
        text.insert(at, other.substr(from, 1 + rng() % 80));
        break;
      }
      default:  // cut the end (a torn file)
        text.resize(at);
        break;
    }
  }
  return text;
}

}  // namespace swarmbox::fuzz
