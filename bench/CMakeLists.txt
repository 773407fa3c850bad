# Speed benchmarks (Google Benchmark). Built with everything else so they never rot; run by hand
# (build/bin/world_benchmark, build/bin/log_benchmark, sws bench raycast), never as timed unit tests.
add_executable(world_benchmark world_benchmark.cc)
target_link_libraries(world_benchmark PRIVATE worlds sim_model benchmark::benchmark sws_warnings)
target_compile_definitions(world_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The ray caster benchmark is `sws bench raycast` (apps/sws/bench_command.cc).


add_executable(log_benchmark log_benchmark.cc)
target_link_libraries(log_benchmark PRIVATE stack_log benchmark::benchmark sws_warnings)
