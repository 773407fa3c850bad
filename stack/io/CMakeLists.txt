sws_library(stack_io
  SOURCES geojson.cc output_files.cc
  DEPS stack_common)
sws_test(stack_io_test
  SOURCES geojson_test.cc output_files_test.cc
  DEPS stack_io)
