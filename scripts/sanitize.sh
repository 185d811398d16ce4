#!/usr/bin/env bash
# The sanitizer and fuzzing jobs of CI (.ci/run runs all three after the main job), each in its
# own build folder:
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan),
#                              the whole ctest suite; leaks inside Mesa's OSMesa are suppressed by
#                              .ci/lsan-osmesa.supp, nothing else
#   scripts/sanitize.sh tsan   ThreadSanitizer build (build-tsan) of the tests that use threads
#                              (sweep workers, the ray sensor's threads, Box2D worlds on threads,
#                              the worker pool and the record stage beside Box2D's step),
#                              run whole (test_base and test_paper_box2d: their threaded tests)
#   scripts/sanitize.sh fuzz   clang-14 libFuzzer build (build-fuzz) of tests/fuzz, run for a fixed
#                              number of inputs from the kept corpus (SWARMBOX_FUZZ_RUNS, 20000)
# Every UBSan finding is an error (-fno-sanitize-recover), as is every ASan/TSan report.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: scripts/sanitize.sh asan|tsan|fuzz}
jobs=${SWARMBOX_JOBS:-2}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
configure() {  # configure DIR FLAGS [CMAKE ARGS...]
  local dir=$1 flags=$2
  shift 2
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWARMBOX_BUILD_BENCH=OFF \
    "${launcher[@]}" -DCMAKE_CXX_FLAGS="$flags -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="$flags" "$@"
}
start=$(date +%s)
case "$mode" in
  asan)
    # Before the build: gtest_discover_tests runs the test binaries to list their tests.
    export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
    export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan-osmesa.supp:print_suppressions=0
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    # Without the Python module: Debian's python3 is not built with ASan, so the module cannot be
    # loaded into it (ASan's runtime must come first); PythonModule runs in the main job.
    configure build-asan "-fsanitize=address,undefined -fno-sanitize-recover=undefined" \
      -DSWARMBOX_BUILD_PYTHON=OFF
    cmake --build build-asan -j "$jobs"
    # Run in the main job instead: the Slurm test drives the cluster with the main build's binary;
    # InstallAndCustomLaw builds examples/custom-law against an install without the sanitizer
    # flags (a packaging test, not a memory one).
    ctest --test-dir build-asan --output-on-failure -j "$jobs" \
      -E '^(SlurmShardedSweep|InstallAndCustomLaw)$'
    ;;
  tsan)
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
    configure build-tsan "-fsanitize=thread"
    targets=(test_sweep test_sweep_cli test_ray_sensor test_box2d test_base test_paper_box2d swarmbox)
    cmake --build build-tsan -j "$jobs" --target "${targets[@]}"
    build-tsan/tests/sim/sweep/test_sweep
    build-tsan/tests/app/test_sweep_cli
    build-tsan/tests/sim/sensing/test_ray_sensor
    build-tsan/tests/sim/physics/test_box2d
    # The worker pool (blocks, the job beside the caller) and a 1,200-robot run on 1-3 threads
    # with the record stage's writing beside Box2D's step (and its profile clock reads).
    build-tsan/tests/sim/base/test_base --gtest_filter='WorkerPool.*'
    build-tsan/tests/sim/run/test_paper_box2d --gtest_filter='Crowd1200.*'
    ;;
  fuzz)
    configure build-fuzz "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
      -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 -DSWARMBOX_FUZZ=ON
    cmake --build build-fuzz -j "$jobs" --target swarmbox_fuzz
    export ASAN_OPTIONS=detect_leaks=1
    mkdir -p build-fuzz/corpus build-fuzz/crashes
    # A fresh copy of the kept corpus: what libFuzzer adds stays in the build folder.
    cp tests/fuzz/corpus/libfuzzer/* build-fuzz/corpus/
    build-fuzz/tests/fuzz/swarmbox_fuzz -runs="${SWARMBOX_FUZZ_RUNS:-20000}" -seed=1 \
      -max_len=65536 -timeout=20 -artifact_prefix=build-fuzz/crashes/ build-fuzz/corpus
    ;;
  *)
    echo "usage: scripts/sanitize.sh asan|tsan|fuzz" >&2
    exit 2
    ;;
esac
echo "sanitize.sh $mode: passed in $(( $(date +%s) - start )) s"
