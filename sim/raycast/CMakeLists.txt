# Ray casting against a MuJoCo model's geoms through a BVH, with mj_ray's exact semantics.
sws_library(sim_raycast
  SOURCES bvh.cc ray_caster.cc
  DEPS mujoco::mujoco stack_common)
# geom_ray.h reproduces MuJoCo's arithmetic operation for operation: never fuse a*b+c into an FMA
# (which a build with -mfma or -march=native would otherwise be allowed to do).
target_compile_options(sim_raycast PRIVATE -ffp-contract=off)

# The mj_ray vs RayCaster benchmark (what `raycast_benchmark` and the sws CLI run), and the lidar
# scan rays it casts along a generated world's sidewalk loop.
sws_library(sim_raycast_benchmark
  SOURCES raycast_benchmark.cc
  DEPS sim_raycast worlds nlohmann_json::nlohmann_json)

sws_test(sim_raycast_test
  SOURCES ray_caster_test.cc
  DEPS sim_raycast sim_raycast_benchmark sim_model worlds Threads::Threads)
target_compile_options(sim_raycast_test PRIVATE -ffp-contract=off)
