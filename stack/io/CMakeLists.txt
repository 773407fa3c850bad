sws_library(stack_io
  SOURCES geojson.cc route_geojson.cc output_files.cc tum_trajectory.cc
  DEPS stack_common fmt::fmt)
sws_test(stack_io_test
  SOURCES geojson_test.cc output_files_test.cc
  DEPS stack_io)

# The run log (.swslog, docs/log-format.md): SQLite, one table per stream.
sws_library(stack_log
  SOURCES recording.cc swslog_schema.cc swslog_sqlite.cc swslog_writer.cc swslog_reader.cc swslog_summary.cc
  DEPS stack_common stack_msgs SQLite::SQLite3 fmt::fmt nlohmann_json::nlohmann_json)
sws_test(stack_log_test
  SOURCES swslog_test.cc
  DEPS stack_log)

# Importers of real datasets (stack/io/import/).
add_subdirectory(import)
