sws_library(worlds
  SOURCES buildings.cc ground.cc materials.cc mjcf_writer.cc pedestrian_crowd.cc pedestrians.cc poles.cc route_network.cc
          scene_geom.cc street_furniture.cc street_layout.cc terrain.cc world.cc world_changes.cc world_files.cc
          world_generator.cc world_spec.cc
  DEPS stack_common stack_io)
target_compile_definitions(worlds PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sws_test(worlds_test
  SOURCES pedestrian_crowd_test.cc world_changes_test.cc world_generator_test.cc world_spec_test.cc
  DEPS worlds)
