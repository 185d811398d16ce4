// A seeded mutator over the readers of untrusted files (fuzz_inputs.hpp): a fixed number of
// mutated inputs per target, the same ones on every run, each of which must be read or refused
// with InputError. Inputs that once broke a reader are kept in tests/fuzz/regressions/<target>/
// and replayed here. SWARMBOX_FUZZ_RUNS sets the number per target (default 1500).
#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "tests/fuzz/fuzz_inputs.hpp"

namespace fs = std::filesystem;

namespace swarmbox::fuzz {
namespace {

std::string scratch_for(Target target) {
  return (fs::temp_directory_path() /
          ("swarmbox_fuzz_" + std::string(name_of(target)) + "_" + std::to_string(::getpid())))
      .string();
}

int runs_per_target() {
  const char* text = std::getenv("SWARMBOX_FUZZ_RUNS");
  return text && std::atoi(text) > 0 ? std::atoi(text) : 1500;
}

/// Runs one input; on anything but success or InputError keeps the input next to the test
/// binary (to be added to tests/fuzz/regressions/) and fails.
void expect_read_or_refused(Target target, const std::string& input, const std::string& label) {
  try {
    run_one(target, input, scratch_for(target));
  } catch (const std::exception& error) {
    const std::string kept = "fuzz-failure-" + std::string(name_of(target)) + "-" + label;
    std::ofstream(kept, std::ios::binary) << input;
    ADD_FAILURE() << name_of(target) << " input " << label << " (kept in " << kept
                  << ") escaped as " << typeid(error).name() << ": " << error.what();
  }
}

class Fuzz : public ::testing::TestWithParam<Target> {
 protected:
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(scratch_for(GetParam()), ignored);
  }
};

TEST_P(Fuzz, MutatedInputsAreReadOrRefusedWithInputError) {
  const Target target = GetParam();
  const std::vector<std::string> seeds = fuzz::seeds(target);
  ASSERT_FALSE(seeds.empty());
  for (std::size_t k = 0; k < seeds.size(); ++k)
    expect_read_or_refused(target, seeds[k], "seed" + std::to_string(k));
  const int runs = runs_per_target();
  std::string input;
  for (int n = 0; n < runs; ++n) {
    // Mostly one step from a seed, sometimes a chain of steps away.
    const std::string& seed = seeds[static_cast<std::size_t>(n) % seeds.size()];
    const std::string& other = seeds[static_cast<std::size_t>(n * 7 + 3) % seeds.size()];
    input = mutate(n % 4 == 3 ? input : seed, other, 0x5eed0000u + static_cast<unsigned>(n));
    expect_read_or_refused(target, input, std::to_string(n));
    if (::testing::Test::HasFailure()) break;  // one kept input is enough to work on
  }
}

TEST_P(Fuzz, KeptRegressionInputsAreReadOrRefused) {
  // The kept inputs of this reader: crash inputs in tests/fuzz/regressions/<target>/ (none kept
  // yet), and the libFuzzer corpus entries whose first byte picks this target (libfuzzer_main.cpp).
  const Target target = GetParam();
  const fs::path source(SWARMBOX_SOURCE_DIR);
  const auto read = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  };
  int replayed = 0;
  std::error_code error;
  const fs::path regressions = source / "tests/fuzz/regressions" / name_of(target);
  if (fs::is_directory(regressions, error))
    for (const auto& entry : fs::directory_iterator(regressions)) {
      expect_read_or_refused(target, read(entry.path()), entry.path().filename().string());
      ++replayed;
    }
  for (const auto& entry : fs::directory_iterator(source / "tests/fuzz/corpus/libfuzzer")) {
    const std::string input = read(entry.path());
    if (input.empty() ||
        kTargets[static_cast<unsigned char>(input[0]) % std::size(kTargets)] != target)
      continue;
    expect_read_or_refused(target, input.substr(1), entry.path().filename().string());
    ++replayed;
  }
  EXPECT_GT(replayed, 0) << "no kept input reaches " << name_of(target);
}

INSTANTIATE_TEST_SUITE_P(Readers, Fuzz, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(name_of(info.param)); });

}  // namespace
}  // namespace swarmbox::fuzz
