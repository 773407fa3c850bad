# Speed benchmarks (Google Benchmark). Built with everything else so they never rot; run by hand
# or through scripts/bench.sh, never as timed unit tests.
add_executable(world_benchmark world_benchmark.cc)
target_link_libraries(world_benchmark PRIVATE worlds sim_model benchmark::benchmark sws_warnings)
target_compile_definitions(world_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# mj_ray vs the BVH ray caster on lidar scans; prints one JSON line last.
add_executable(raycast_benchmark raycast_benchmark.cc)
target_link_libraries(raycast_benchmark PRIVATE sim_raycast_benchmark sim_model worlds CLI11::CLI11 sws_warnings)
target_compile_definitions(raycast_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(log_benchmark log_benchmark.cc)
target_link_libraries(log_benchmark PRIVATE stack_log benchmark::benchmark sws_warnings)
