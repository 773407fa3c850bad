# Importers of real datasets into .swslog run logs (docs/datasets.md).
sws_library(stack_import
  SOURCES acfr_text.cc acfr_victoria_park.cc acfr_car_park.cc range_bearing.cc
  DEPS stack_log stack_common stack_msgs fmt::fmt nlohmann_json::nlohmann_json)
sws_test(stack_import_test
  SOURCES acfr_import_test.cc
  DEPS stack_import)
