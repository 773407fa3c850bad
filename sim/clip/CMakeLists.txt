# Off-screen clips of logged runs, encoded by ffmpeg.
sws_library(sim_clip
  SOURCES log_clip.cc
  DEPS sim_render sim_simulation sim_vehicle sim_model stack_log worlds robot_spec)
