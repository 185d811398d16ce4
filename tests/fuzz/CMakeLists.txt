# Fuzzing the readers of untrusted files (scenario loader, trajectory.csv, results.csv and
# sweep.json of --merge): a seeded mutator on every ctest run, and a libFuzzer driver for clang.
swarmbox_add_test(test_fuzz SOURCES test_fuzz.cpp fuzz_inputs.cpp
  LIBS swarmbox_sweep swarmbox_recording swarmbox_scenario)

# SWARMBOX_FUZZ=ON (clang only; scripts/sanitize.sh fuzz configures it): build with
# -fsanitize=fuzzer-no-link,address,undefined everywhere and link this driver with libFuzzer.
if(SWARMBOX_FUZZ)
  add_executable(swarmbox_fuzz libfuzzer_main.cpp fuzz_inputs.cpp)
  target_include_directories(swarmbox_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(swarmbox_fuzz PRIVATE
    SWARMBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SWARMBOX_SCENARIO_DIR="${SWARMBOX_SCENARIO_DIR}")
  target_link_libraries(swarmbox_fuzz PRIVATE swarmbox_sweep swarmbox_recording swarmbox_scenario)
  target_link_options(swarmbox_fuzz PRIVATE -fsanitize=fuzzer)
endif()
