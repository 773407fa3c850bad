add_executable(sws main.cc bench_command.cc clip_command.cc import_command.cc localize_command.cc calibrate_command.cc log_command.cc map_command.cc progress_bar.cc run_command.cc seed_list.cc sim_command.cc world_command.cc)
target_link_libraries(sws PRIVATE sim_raycast_benchmark sim_range_bearing sim_clip scenarios_record scenarios_localize scenarios_run sim_render sim_plot stack_import stack_mapping stack_log sim_world_views worlds stack_io stack_common CLI11::CLI11 spdlog::spdlog sws_warnings)
target_include_directories(sws PRIVATE ${PROJECT_SOURCE_DIR})
