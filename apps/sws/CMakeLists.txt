add_executable(sws main.cc world_command.cc)
target_link_libraries(sws PRIVATE sim_world_views worlds stack_io stack_common CLI11::CLI11 spdlog::spdlog sws_warnings)
target_include_directories(sws PRIVATE ${PROJECT_SOURCE_DIR})
