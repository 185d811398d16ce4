# tests of render/
swarmbox_add_test(test_render
  SOURCES test_viewport.cpp test_simplify.cpp test_tessellate.cpp test_draw_list.cpp test_render_image.cpp
    test_sweep_plot.cpp
  LIBS swarmbox_render PkgConfig::STB)
