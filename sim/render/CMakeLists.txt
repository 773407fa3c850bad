# Off-screen rendering of a MuJoCo scene with map-style overlays, into RGB images and PNG files.
# OSMesa is linked directly (before any GLVND libGL) so the GL symbols MuJoCo calls resolve to it.
sws_library(sim_render
  SOURCES bitmap_font.cc box_plot.cc camera_view.cc image.cc offscreen_context.cc plot_axis.cc trajectory_plot.cc
          offscreen_renderer.cc overlay_geoms.cc overlay_2d.cc
  DEPS sws_osmesa mujoco::mujoco PNG::PNG Eigen3::Eigen stack_common)

sws_test(sim_render_test
  SOURCES camera_view_test.cc image_test.cc offscreen_renderer_test.cc
  DEPS sim_render sim_model)

# Software box plots and trajectory plots with a built-in bitmap font.
sws_test(sim_box_plot_test
  SOURCES box_plot_test.cc trajectory_plot_test.cc
  DEPS sim_render)

# Pictures of generated worlds (sws world render).
sws_library(sim_world_views
  SOURCES world_views.cc
  DEPS sim_render sim_model worlds)
sws_test(sim_world_views_test
  SOURCES world_views_test.cc
  DEPS sim_world_views)
