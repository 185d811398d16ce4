// The inputs swarmbox reads from untrusted files, as fuzz targets: a scenario file, a
// trajectory.csv (render), and a shard folder's results.csv and sweep.json (--merge, --resume).
// Each must either be read or be refused with InputError; any other exception, a crash, a hang
// or a sanitizer report is a bug. Used by the seeded mutator of test_fuzz (every ctest run, and
// under ASan/UBSan in CI) and by the libFuzzer driver libfuzzer_main.cpp (SWARMBOX_FUZZ=ON).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbox::fuzz {

enum class Target : std::uint8_t { scenario, trajectory, results, manifest };
inline constexpr Target kTargets[] = {Target::scenario, Target::trajectory, Target::results,
                                      Target::manifest};
const char* name_of(Target target);

/// Feeds `bytes` to `target`. Returns normally when the input was read or refused with
/// InputError; lets anything else escape. Writes its files under `scratch` (a folder it may
/// empty and reuse).
void run_one(Target target, const std::string& bytes, const std::string& scratch);

/// Valid inputs of `target` to mutate from: files of tests/fuzz/corpus/<target>/ and ones made
/// here (a trajectory.csv, a results.csv and a sweep.json of a small plan).
std::vector<std::string> seeds(Target target);

/// `input` changed a little, deterministically from `random`: bytes flipped, inserted, deleted
/// or repeated, tokens that readers trip over (quotes, line ends, nan, huge numbers, NUL, NEL)
/// inserted, or a piece of `other` spliced in.
std::string mutate(const std::string& input, const std::string& other, std::uint64_t random);

}  // namespace swarmbox::fuzz
