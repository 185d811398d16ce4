# tests of render/
swarmbox_add_test(test_render
  SOURCES test_viewport.cpp test_simplify.cpp test_tessellate.cpp test_draw_list.cpp test_render_image.cpp
    test_sweep_plot.cpp test_motion.cpp test_stills.cpp
  LIBS swarmbox_render PkgConfig::STB)

# The video (MP4 and GIF) of a real run, read back by ffprobe/ffmpeg and a GIF block reader; and
# the replay page in Debian's headless chromium through chromedriver. Both skip (77) where those
# tools are missing, and fail under CI=true instead (scripts/install-deps.sh installs them).
add_test(NAME VideoOutputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/video_test.py $<TARGET_FILE:swarmbox>)
add_test(NAME ReplayPageInBrowser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.py
          $<TARGET_FILE:swarmbox>)
set_tests_properties(VideoOutputs ReplayPageInBrowser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# One progress bar over the figures of `render --plots` on a terminal (script(1)), none under -q.
add_test(NAME FigureProgress
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/figure_progress_test.py
          $<TARGET_FILE:swarmbox>)
set_tests_properties(FigureProgress PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
  ENVIRONMENT "SWARMBOX_SCENARIOS=${PROJECT_SOURCE_DIR}/scenarios")
