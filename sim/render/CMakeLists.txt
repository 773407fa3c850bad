# Off-screen rendering of a MuJoCo scene with map-style overlays, into RGB images and PNG files.
# OSMesa is linked directly (before any GLVND libGL) so the GL symbols MuJoCo calls resolve to it.
sws_library(sim_render
  SOURCES camera_view.cc offscreen_context.cc offscreen_renderer.cc overlay_geoms.cc overlay_2d.cc
  DEPS sim_plot sws_osmesa mujoco::mujoco PNG::PNG Eigen3::Eigen stack_common)

sws_test(sim_render_test
  SOURCES camera_view_test.cc offscreen_renderer_test.cc
  DEPS sim_render sim_model)

# Pictures of generated worlds (sws world render).
sws_library(sim_world_views
  SOURCES world_views.cc
  DEPS sim_render sim_model worlds)
sws_test(sim_world_views_test
  SOURCES world_views_test.cc
  DEPS sim_world_views)
