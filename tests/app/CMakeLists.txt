# tests of app/: end-to-end tests that run the real swarmbox binary (SWARMBOX_EXE).
swarmbox_add_test(test_cli SOURCES test_cli.cpp test_cli_bad_input.cpp test_recording_formats.cpp
  LIBS util nlohmann_json::nlohmann_json)
add_dependencies(test_cli swarmbox)

# Spawns the real binary, so it must exist before the test runs.
swarmbox_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS swarmbox_sweep)
add_dependencies(test_sweep_cli swarmbox)

# The SweepSummary -> plot data conversion of app/sweep_figures.cpp (compiled in: app/ is no library).
swarmbox_add_test(test_sweep_figures
  SOURCES test_sweep_figures.cpp ${PROJECT_SOURCE_DIR}/app/sweep_figures.cpp
  LIBS swarmbox_sweep swarmbox_render)

# Sweep shards on a real one-node Slurm cluster (issue 5). Skipped (exit 77) where Slurm is not
# installed or not root; CI installs it and sets SWARMBOX_REQUIRE_SLURM=1 so it must pass there.
add_test(NAME SlurmShardedSweep
  COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/run_slurm_test.sh $<TARGET_FILE:swarmbox>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmShardedSweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# The shipped obstacle courses and generated obstacle fields through the real binary.
swarmbox_add_test(test_courses_cli SOURCES test_courses_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_courses_cli swarmbox)

# The figures' title and scene of a run (app/figures.cpp).
swarmbox_add_test(test_figures SOURCES test_figures.cpp LIBS swarmbox_app)

# Start-up: the video encoder's libraries (libavcodec, libavformat, libswscale and their ~70
# dependencies) are loaded when the first MP4 is written, not by every command (a sweep, `run
# --no-png`). The dynamic loader's own list of what it loads for `swarmbox --version` must not
# name them; test_render's MP4 tests prove the loading on first use.
if(TARGET PkgConfig::LIBAV)
  add_test(NAME StartupLoadsNoVideoLibraries
    COMMAND sh -c "out=$(LD_DEBUG=files \"$0\" --version 2>&1) || exit 1; \
echo \"$out\" | grep -q 'file=libc.so' || { echo 'LD_DEBUG gave no list'; exit 1; }; \
! echo \"$out\" | grep -E 'file=lib(avcodec|avformat|swscale|avutil)'"
            $<TARGET_FILE:swarmbox>)
endif()

# A machine without the video libraries (an LD_PRELOAD shim makes their dlopen fail): runs still
# work, and `render --video F.mp4` says which library is missing and what to install, exit 1,
# writing nothing.
if(TARGET PkgConfig::LIBAV)
  add_library(no_libav_preload MODULE no_libav_preload.cpp)
  target_link_libraries(no_libav_preload PRIVATE ${CMAKE_DL_LIBS})
  # Plain code in the sanitizer jobs too: it is loaded before their runtimes.
  target_compile_options(no_libav_preload PRIVATE -fno-sanitize=all)
  add_test(NAME RenderVideoWithoutLibavSaysWhatToInstall
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_libav_test.sh $<TARGET_FILE:swarmbox>
            $<TARGET_FILE:no_libav_preload>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(RenderVideoWithoutLibavSaysWhatToInstall PROPERTIES
    ENVIRONMENT "SWARMBOX_SCENARIOS=${PROJECT_SOURCE_DIR}/scenarios")
endif()
