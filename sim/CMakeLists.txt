add_subdirectory(model)
add_subdirectory(vehicle)
add_subdirectory(simulation)
add_subdirectory(render)
