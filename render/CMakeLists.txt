# Recording -> PNG. OSMesa + stb only; never links the physics.
# Recording -> draw list (phase_plot, time_series, figure; pure) -> triangles (tessellate) ->
# pixels (raster + gl_context, the only file that touches GL) -> PNG (png, stb).
swarmbox_layer(render FOLDER render
  SOURCES colour.cpp viewport.cpp figure.cpp phase_plot.cpp time_series.cpp simplify.cpp
          tessellate.cpp font.cpp gl_context.cpp raster.cpp png.cpp sweep_plot.cpp render.cpp
  LAYERS recording base PRIVATE PkgConfig::OSMESA PkgConfig::STB)

# A small viewer for the renderer's own development: writes demo figures of a synthetic run.
add_executable(swarmbox_render_demo render_demo.cpp)
target_link_libraries(swarmbox_render_demo PRIVATE swarmbox_render swarmbox_warnings)
