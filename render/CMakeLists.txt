# Recording -> PNG. OSMesa, libpng and stb only; never links the physics.
# Recording -> draw list (phase_plot, time_series, figure; pure) -> triangles (tessellate) ->
# pixels (raster + gl_context, the only file that touches GL) -> PNG (png: libpng; JPEG and reading: stb).
# The moving views: video (video_frame -> raster -> mp4_writer (libavcodec) | gif_writer
# (giflib)) and the replay page (replay_html), both from motion.hpp's frames and graph edges.
swarmbox_layer(render FOLDER render
  SOURCES colour.cpp viewport.cpp figure.cpp phase_plot.cpp time_series.cpp simplify.cpp
          tessellate.cpp font.cpp gl_context.cpp raster.cpp png.cpp sweep_plot.cpp render.cpp
          motion.cpp video_frame.cpp palette.cpp video.cpp mp4_writer.cpp
          gif_writer.cpp replay_html.cpp
  LAYERS recording base PRIVATE PkgConfig::OSMESA PkgConfig::STB PkgConfig::PNG)

# The replay page's template (HTML + script) compiled in as one string constant.
set(replay_page_inc ${CMAKE_CURRENT_BINARY_DIR}/generated/render/replay_page.inc)
add_custom_command(OUTPUT ${replay_page_inc}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html
          -DOUT=${replay_page_inc} -DNAME=kReplayPage -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS replay_page.html ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding render/replay_page.html"
  VERBATIM)
target_sources(swarmbox_render PRIVATE ${replay_page_inc})
target_include_directories(swarmbox_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The encoders are optional, so that a machine without them (a cluster node without the -dev
# packages) still builds swarmbox; `render --video` then says what to install.
# libav* is compiled against but not linked: mp4_writer.cpp loads it (dlopen) when the first
# MP4 is written, so that commands that write no video do not load its ~70 shared libraries.
if(TARGET PkgConfig::LIBAV)
  target_include_directories(swarmbox_render SYSTEM PRIVATE
                             $<TARGET_PROPERTY:PkgConfig::LIBAV,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_options(swarmbox_render PRIVATE
                         $<TARGET_PROPERTY:PkgConfig::LIBAV,INTERFACE_COMPILE_OPTIONS>)
  target_link_libraries(swarmbox_render PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(swarmbox_render PRIVATE SWARMBOX_HAVE_LIBAV=1)
endif()
if(TARGET GIF::GIF)
  target_link_libraries(swarmbox_render PRIVATE GIF::GIF)
  target_compile_definitions(swarmbox_render PRIVATE SWARMBOX_HAVE_GIFLIB=1)
endif()

# A small viewer for the renderer's own development: writes demo figures of a synthetic run.
add_executable(swarmbox_render_demo render_demo.cpp)
target_link_libraries(swarmbox_render_demo PRIVATE swarmbox_render swarmbox_warnings)
