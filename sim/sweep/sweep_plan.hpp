// A sweep's plan: the Cartesian product of the swept values (`--param key.path=SPEC`, in the
// order given, the first key varying slowest) times the seeds, as a list of runs with stable ids.
// The plan is pure data computed from the command line and the scenario's own seed, so the same
// command always gives the same ids, overrides and seeds; sweep.json records it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {

/// One swept key and the values it takes, as strings exactly as they will be passed to `--set`.
struct ParamSpec {
  std::string path;                 ///< scenario key path, e.g. "controller.c"
  std::vector<std::string> values;  ///< in the order of the spec
};

/// Expands SPEC: `a,b,c` (any strings) or `lo:hi:step` (inclusive, lo + k*step for k = 0..n with
/// n = round((hi - lo) / step), each value printed as the shortest decimal that names it, so
/// `0.1:0.3:0.1` gives 0.1,0.2,0.3). `where` prefixes error messages. Throws InputError.
std::vector<std::string> expand_param_values(const std::string& spec, const std::string& where);

/// Parses `key.path=SPEC` (one `--param`). Throws InputError.
ParamSpec parse_param(const std::string& text);

/// `--shard I/N`: this process runs the runs whose index % count == index - 1.
struct Shard {
  int index = 1;  ///< 1-based, 1..count (a Slurm array's $SLURM_ARRAY_TASK_ID)
  int count = 1;
  bool operator==(const Shard&) const = default;
};

/// Parses "I/N" with 1 <= I <= N. Throws InputError.
Shard parse_shard(const std::string& text);

/// Everything the plan is computed from.
struct SweepRequest {
  std::string scenario;           ///< SCENARIO as given on the command line (path or name)
  std::vector<Override> sets;     ///< `--set` overrides applied to every run, in order
  std::vector<ParamSpec> params;  ///< swept keys, in order
  int seeds = 1;                  ///< seeds per grid point
  std::uint64_t base_seed = 1;    ///< the scenario's seed after `sets`
  /// The program replay commands name: `swarmbox`, or a user's own executable built on the
  /// library with its own laws (docs/cpp-law.md). Not part of the plan's hash.
  std::string program = "swarmbox";
};

/// One run of the plan.
struct PlannedRun {
  std::size_t index = 0;            ///< position in the full plan
  std::string id;                   ///< "r0007": zero-padded index, at least 4 digits
  std::vector<std::string> values;  ///< one per swept key
  int seed_index = 0;               ///< 0..seeds-1
  std::uint64_t seed = 0;           ///< base_seed + seed_index
  /// The complete `--set` list of this run: sets, then the swept values, then seed=...
  std::vector<Override> overrides;
};

struct SweepPlan {
  SweepRequest request;
  std::vector<PlannedRun> runs;
  /// 16 hex digits naming the whole plan (scenario, sets, params, seeds, base seed): two folders
  /// belong to the same sweep exactly when their hashes agree.
  std::string hash;
};

/// The seed of seed index s: the scenario seed plus s, so seed index 0 is the scenario's own run.
std::uint64_t sweep_seed(std::uint64_t base_seed, int seed_index);

/// Builds the plan. Throws InputError for an empty value list, a key swept twice or also given
/// with --set, a swept `seed` (use --seeds), seeds < 1 or a plan of more than 10 million runs.
SweepPlan make_sweep_plan(const SweepRequest& request);

/// True when `run` belongs to `shard`.
bool in_shard(const PlannedRun& run, const Shard& shard);

/// "key=value" as given to --set.
std::string override_text(const Override& override_);

/// The one command that replays a run alone:
/// `swarmbox run SCENARIO --set k=v ... --set seed=N` (shell-quoted where needed).
std::string replay_command(const SweepPlan& plan, const PlannedRun& run);

/// 16 hex digits of a 64-bit FNV-1a hash of a run's override list.
std::string overrides_hash(const std::vector<Override>& overrides);

/// sweep.json: the request, plan hash, shard (null for the whole plan) and per run id the
/// overrides, their hash, the seed and the replay command.
std::string sweep_json(const SweepPlan& plan, const std::optional<Shard>& shard);

/// What sweep.json says, enough to rebuild the plan (make_sweep_plan(request)) and to compare.
struct SweepManifest {
  SweepRequest request;
  std::string hash;
  std::optional<Shard> shard;
};

/// Reads DIR/sweep.json. Throws InputError naming the file when it is missing or malformed.
SweepManifest read_sweep_manifest(const std::string& path);

}  // namespace swarmbox
