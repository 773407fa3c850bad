# Speed benchmarks (Google Benchmark). Built with everything else so they never rot; run by hand
# or through scripts/bench.sh, never as timed unit tests.
add_executable(world_benchmark world_benchmark.cc)
target_link_libraries(world_benchmark PRIVATE worlds sim_model benchmark::benchmark sws_warnings)
target_compile_definitions(world_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
