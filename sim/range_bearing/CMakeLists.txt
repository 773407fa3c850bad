# A synthetic range-bearing dataset with an indoor multi-robot recording's traits, for tests and
# the range-bearing benchmark (docs/range-bearing.md).
sws_library(sim_range_bearing
  SOURCES arena_dataset.cc
  DEPS stack_localization stack_io stack_common fmt::fmt)
