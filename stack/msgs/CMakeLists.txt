# Plain message structs shared by every part: time, frame, Eigen values; no behaviour.
add_library(stack_msgs INTERFACE)
target_include_directories(stack_msgs INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(stack_msgs INTERFACE stack_common Eigen3::Eigen)
