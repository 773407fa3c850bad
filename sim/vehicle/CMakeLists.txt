# The robot in MuJoCo: its bodies and actuators, and the motion control module.
sws_library(sim_vehicle
  SOURCES motion_control.cc robot_mjcf.cc
  DEPS mujoco::mujoco robot_spec worlds stack_msgs fmt::fmt)
