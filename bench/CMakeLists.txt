# Speed benchmarks (Google Benchmark). Built with everything else so they never rot; run by hand
# (build/bin/world_benchmark, build/bin/log_benchmark, sws bench raycast), never as timed unit tests.
add_executable(world_benchmark world_benchmark.cc)
target_link_libraries(world_benchmark PRIVATE worlds sim_model benchmark::benchmark sws_warnings)
target_compile_definitions(world_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The ray caster benchmark is `sws bench raycast` (apps/sws/bench_command.cc).


add_executable(log_benchmark log_benchmark.cc)
target_link_libraries(log_benchmark PRIVATE stack_log benchmark::benchmark sws_warnings)

# Victoria Park EKF SLAM quality and speed (bench/victoria_park_benchmark.cc); reads
# ../shared/datasets/victoria_park and skips when it is absent.
add_executable(victoria_park_benchmark victoria_park_benchmark.cc)
target_link_libraries(victoria_park_benchmark PRIVATE stack_mapping stack_localization stack_import CLI11::CLI11
                      nlohmann_json::nlohmann_json sws_warnings)
target_compile_definitions(victoria_park_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Pole detection quality on the real ACFR Car Park set (skips when ../shared/datasets is absent).
add_executable(car_park_benchmark car_park_benchmark.cc)
target_link_libraries(car_park_benchmark PRIVATE stack_import stack_perception_2d stack_localization fmt::fmt sws_warnings)
target_compile_definitions(car_park_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Car Park EKF SLAM against the 15 surveyed poles (bench/car_park_slam_benchmark.cc); reads
# ../shared/datasets/acfr_car_park and skips when it is absent.
add_executable(car_park_slam_benchmark car_park_slam_benchmark.cc)
target_link_libraries(car_park_slam_benchmark PRIVATE stack_mapping stack_localization stack_import stack_perception_2d
                      CLI11::CLI11 nlohmann_json::nlohmann_json sws_warnings)
target_compile_definitions(car_park_slam_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Localization on the Car Park's 15 surveyed poles with the chair's particle filter
# (bench/car_park_localization_benchmark.cc); skips when ../shared/datasets is absent.
add_executable(car_park_localization_benchmark car_park_localization_benchmark.cc)
target_link_libraries(car_park_localization_benchmark PRIVATE stack_localization stack_import stack_perception_2d
                      CLI11::CLI11 nlohmann_json::nlohmann_json sws_warnings)
target_compile_definitions(car_park_localization_benchmark PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Euclidean clustering: PCL's k-d tree extraction against the voxel-grid union-find.
add_executable(clustering_benchmark clustering_benchmark.cc)
target_link_libraries(clustering_benchmark PRIVATE stack_perception benchmark::benchmark sws_warnings)

# Rear-lidar pole detections on a simulated trike log against the world's true poles
# (bench/rear_pole_detection_benchmark.cc): the refinement's input biases.
add_executable(rear_pole_detection_benchmark rear_pole_detection_benchmark.cc)
target_link_libraries(rear_pole_detection_benchmark PRIVATE scenarios_localize stack_mapping CLI11::CLI11 nlohmann_json::nlohmann_json sws_warnings)

# The chair's particle-filter update against particles and map size (bench/localization_benchmark.cc).
add_executable(localization_benchmark localization_benchmark.cc)
target_link_libraries(localization_benchmark PRIVATE stack_localization benchmark::benchmark sws_warnings)
