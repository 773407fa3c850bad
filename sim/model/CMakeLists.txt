sws_library(sim_model
  SOURCES model_loader.cc
  DEPS mujoco::mujoco stack_common fmt::fmt)
