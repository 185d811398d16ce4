// libFuzzer driver (clang, SWARMBOX_FUZZ=ON): the first byte picks the target, the rest is the
// input. Run a fixed number of inputs from the kept corpus, e.g.
//   build-fuzz/tests/fuzz/swarmbox_fuzz -runs=20000 tests/fuzz/corpus/libfuzzer
// A crash input it writes (crash-<hash>) goes into tests/fuzz/regressions/<target>/ (without its
// first byte), where test_fuzz replays it on every ctest run.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using swarmbox::fuzz::kTargets;
  if (size == 0) return 0;
  const auto target = kTargets[data[0] % std::size(kTargets)];
  static const std::string scratch = "/tmp/swarmbox_libfuzzer_" + std::to_string(::getpid());
  swarmbox::fuzz::run_one(target, std::string(reinterpret_cast<const char*>(data) + 1, size - 1),
                          scratch);
  return 0;
}
