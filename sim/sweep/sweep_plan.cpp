#include "sim/sweep/sweep_plan.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sim/base/errors.hpp"
#include "sim/base/json.hpp"
#include "sim/base/number_text.hpp"
#include "sim/base/shell_quote.hpp"

namespace swarmbox {

namespace {

constexpr std::size_t kMaxRuns = 10'000'000;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

std::optional<double> parse_number(std::string text) {
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

/// The shortest decimal within `tolerance` of `value`, so that 0.1 + 2 * 0.1 prints as 0.3.
std::string shortest_decimal_near(double value, double tolerance) {
  if (std::abs(value) <= tolerance) return "0";
  for (int precision = 1; precision <= 17; ++precision) {
    const double candidate = std::strtod(significant_number(value, precision).c_str(), nullptr);
    if (std::abs(candidate - value) <= tolerance) return shortest_number(candidate);
  }
  return shortest_number(value);
}

std::vector<std::string> expand_range(const std::string& spec, const std::string& where) {
  const auto parts = split(spec, ':');
  if (parts.size() != 3)
    throw InputError(where + ": a range is lo:hi:step (three numbers), got \"" + spec + "\"");
  const char* names[] = {"lo", "hi", "step"};
  double numbers[3];
  for (int i = 0; i < 3; ++i) {
    const auto number = parse_number(parts[i]);
    if (!number)
      throw InputError(where + ": " + names[i] + " of range \"" + spec +
                       "\" must be a number, got \"" + parts[i] + "\"");
    numbers[i] = *number;
  }
  const double lo = numbers[0], hi = numbers[1], step = numbers[2];
  if (step == 0.0) throw InputError(where + ": step of range \"" + spec + "\" must not be 0");
  const double steps = (hi - lo) / step;
  if (steps < -1e-9)
    throw InputError(where + ": range \"" + spec + "\" never reaches hi (step has the wrong sign)");
  if (steps > static_cast<double>(kMaxRuns))
    throw InputError(where + ": range \"" + spec + "\" has more than 10 million values");
  const double n = std::round(steps);
  // Robust to floating point, but a range that does not land on hi is a typo worth reporting.
  if (std::abs(steps - n) > 1e-6)
    throw InputError(where + ": range \"" + spec + "\": hi - lo is not a whole number of steps (" +
                     shortest_number(steps) + "); the values would stop at " +
                     shortest_number(lo + std::floor(steps) * step));
  const double tolerance = std::abs(step) * 1e-9;
  std::vector<std::string> values;
  for (std::int64_t k = 0; k <= static_cast<std::int64_t>(n); ++k)
    values.push_back(shortest_decimal_near(lo + static_cast<double>(k) * step, tolerance));
  return values;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string hex16(std::uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

/// "k=v" -> {k, v}; sweep.json only holds overrides that were already parsed once.
Override split_override(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos) throw std::invalid_argument("bad override " + text);
  return {text.substr(0, equals), text.substr(equals + 1)};
}

std::string run_id(std::size_t index, std::size_t total) {
  const std::size_t width =
      std::max<std::size_t>(4, std::to_string(total == 0 ? 0 : total - 1).size());
  std::string id = std::to_string(index);
  id.insert(id.begin(), width - std::min(width, id.size()), '0');
  id.insert(id.begin(), 'r');
  return id;
}

}  // namespace

std::vector<std::string> expand_param_values(const std::string& spec, const std::string& where) {
  if (spec.empty()) throw InputError(where + ": no values (SPEC is a,b,c or lo:hi:step)");
  if (spec.find(':') != std::string::npos) return expand_range(spec, where);
  auto values = split(spec, ',');
  std::set<std::string> seen;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i].empty())
      throw InputError(where + ": value " + std::to_string(i + 1) + " of \"" + spec +
                       "\" is empty");
    if (!seen.insert(values[i]).second)
      throw InputError(where + ": value \"" + values[i] + "\" is listed twice in \"" + spec + "\"");
  }
  return values;
}

ParamSpec parse_param(const std::string& text) {
  const auto equals = text.find('=');
  const std::string where = "--param " + text;
  if (equals == std::string::npos)
    throw InputError(where + ": expected key.path=SPEC (e.g. controller.c=4,8 or u_d=0.1:0.5:0.1)");
  ParamSpec param;
  param.path = text.substr(0, equals);
  if (param.path.empty()) throw InputError(where + ": the key path before '=' is empty");
  param.values = expand_param_values(text.substr(equals + 1), where);
  return param;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const std::string where = "--shard " + text;
  int index = 0, count = 0;
  auto parse_int = [](const std::string& part, int& out) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), out);
    return !part.empty() && error == std::errc() && end == part.data() + part.size();
  };
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), index) ||
      !parse_int(text.substr(slash + 1), count))
    throw InputError(where + ": expected I/N with whole numbers, e.g. 2/3");
  if (count < 1 || index < 1 || index > count)
    throw InputError(where + ": I must be in 1..N (1-based, like $SLURM_ARRAY_TASK_ID)");
  return {index, count};
}

std::uint64_t sweep_seed(std::uint64_t base_seed, int seed_index) {
  return base_seed + static_cast<std::uint64_t>(seed_index);
}

std::string override_text(const Override& override_) {
  return override_.path + "=" + override_.value;
}

SweepPlan make_sweep_plan(const SweepRequest& request) {
  std::vector<std::string> problems;
  if (request.seeds < 1)
    problems.push_back("--seeds " + std::to_string(request.seeds) + ": must be at least 1");
  std::set<std::string> swept;
  for (const auto& param : request.params) {
    if (param.values.empty()) problems.push_back("--param " + param.path + ": no values");
    if (param.path == "seed")
      problems.push_back(
          "--param seed: the seed is derived per run; use --seeds N (and --set seed=S for the "
          "base)");
    if (!swept.insert(param.path).second)
      problems.push_back("--param " + param.path + ": this key is swept twice");
  }
  for (const auto& set : request.sets)
    if (swept.count(set.path))
      problems.push_back("--set " + override_text(set) + ": this key is also swept by --param");
  double total = request.seeds;
  for (const auto& param : request.params) total *= static_cast<double>(param.values.size());
  if (total > static_cast<double>(kMaxRuns))
    problems.push_back("the plan has " + shortest_number(total) + " runs, more than 10 million");
  if (!problems.empty()) throw InputError(problems);

  SweepPlan plan;
  plan.request = request;
  const auto count = static_cast<std::size_t>(total);
  plan.runs.reserve(count);
  for (std::size_t index = 0; index < count; ++index) {
    PlannedRun run;
    run.index = index;
    run.id = run_id(index, count);
    run.seed_index = static_cast<int>(index % static_cast<std::size_t>(request.seeds));
    run.seed = sweep_seed(request.base_seed, run.seed_index);
    // The last key varies fastest (after the seeds): mixed-radix digits from the right.
    std::size_t rest = index / static_cast<std::size_t>(request.seeds);
    run.values.resize(request.params.size());
    for (std::size_t k = request.params.size(); k-- > 0;) {
      const auto& values = request.params[k].values;
      run.values[k] = values[rest % values.size()];
      rest /= values.size();
    }
    run.overrides = request.sets;
    for (std::size_t k = 0; k < request.params.size(); ++k)
      run.overrides.push_back({request.params[k].path, run.values[k]});
    run.overrides.push_back({"seed", std::to_string(run.seed)});
    plan.runs.push_back(std::move(run));
  }

  std::ostringstream canonical;
  canonical << "scenario\n" << request.scenario << "\nsets\n";
  for (const auto& set : request.sets) canonical << override_text(set) << '\n';
  for (const auto& param : request.params) {
    canonical << "param\n" << param.path << '\n';
    for (const auto& value : param.values) canonical << value << '\n';
  }
  canonical << "seeds\n" << request.seeds << "\nbase_seed\n" << request.base_seed << '\n';
  plan.hash = hex16(fnv1a(canonical.str()));
  return plan;
}

bool in_shard(const PlannedRun& run, const Shard& shard) {
  return run.index % static_cast<std::size_t>(shard.count) ==
         static_cast<std::size_t>(shard.index - 1);
}

std::string replay_command(const SweepPlan& plan, const PlannedRun& run) {
  std::string command =
      shell_quote(plan.request.program) + " run " + shell_quote(plan.request.scenario);
  for (const auto& override_ : run.overrides)
    command += " --set " + shell_quote(override_text(override_));
  return command;
}

std::string overrides_hash(const std::vector<Override>& overrides) {
  std::string joined;
  for (const auto& override_ : overrides) joined += override_text(override_) + '\n';
  return hex16(fnv1a(joined));
}

std::string sweep_json(const SweepPlan& plan, const std::optional<Shard>& shard) {
  const auto& request = plan.request;
  std::ostringstream out;
  out << "{\n  \"format\": 1,\n  \"scenario\": " << json::quote(request.scenario) << ",\n";
  out << "  \"sets\": [";
  for (std::size_t i = 0; i < request.sets.size(); ++i)
    out << (i ? ", " : "") << json::quote(override_text(request.sets[i]));
  out << "],\n  \"params\": [";
  for (std::size_t i = 0; i < request.params.size(); ++i) {
    out << (i ? ",\n    " : "\n    ") << "{\"path\": " << json::quote(request.params[i].path)
        << ", \"values\": [";
    for (std::size_t v = 0; v < request.params[i].values.size(); ++v)
      out << (v ? ", " : "") << json::quote(request.params[i].values[v]);
    out << "]}";
  }
  out << (request.params.empty() ? "" : "\n  ") << "],\n";
  out << "  \"seeds\": " << request.seeds << ",\n  \"base_seed\": " << request.base_seed << ",\n";
  out << "  \"seed_rule\": \"seed = base_seed + seed index (0..seeds-1)\",\n";
  out << "  \"plan_hash\": " << json::quote(plan.hash) << ",\n";
  if (shard)
    out << "  \"shard\": {\"index\": " << shard->index << ", \"count\": " << shard->count << "},\n";
  else
    out << "  \"shard\": null,\n";
  out << "  \"runs\": [";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const auto& run = plan.runs[i];
    out << (i ? ",\n    " : "\n    ") << "{\"id\": " << json::quote(run.id)
        << ", \"seed\": " << run.seed << ", \"overrides\": [";
    for (std::size_t k = 0; k < run.overrides.size(); ++k)
      out << (k ? ", " : "") << json::quote(override_text(run.overrides[k]));
    out << "], \"overrides_hash\": " << json::quote(overrides_hash(run.overrides))
        << ", \"replay\": " << json::quote(replay_command(plan, run)) << "}";
  }
  out << (plan.runs.empty() ? "" : "\n  ") << "]\n}\n";
  return out.str();
}

SweepManifest read_sweep_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the sweep plan (is this a sweep folder?)");
  try {
    const nlohmann::json root = nlohmann::json::parse(in);
    SweepManifest manifest;
    auto& request = manifest.request;
    request.scenario = root.at("scenario").get<std::string>();
    for (const auto& set : root.at("sets"))
      request.sets.push_back(split_override(set.get<std::string>()));
    for (const auto& param : root.at("params")) {
      ParamSpec spec;
      spec.path = param.at("path").get<std::string>();
      for (const auto& value : param.at("values")) spec.values.push_back(value.get<std::string>());
      request.params.push_back(std::move(spec));
    }
    request.seeds = root.at("seeds").get<int>();
    request.base_seed = root.at("base_seed").get<std::uint64_t>();
    manifest.hash = root.at("plan_hash").get<std::string>();
    if (root.contains("shard") && !root.at("shard").is_null())
      manifest.shard =
          Shard{root.at("shard").at("index").get<int>(), root.at("shard").at("count").get<int>()};
    return manifest;
  } catch (const std::exception& e) {
    throw InputError(path + ": not a valid sweep.json: " + e.what());
  }
}

}  // namespace swarmbox
