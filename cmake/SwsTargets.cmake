# Helpers that give every project target the same warnings and layout.

add_library(sws_warnings INTERFACE)
target_compile_options(sws_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# sws_library(NAME SOURCES ... DEPS ...): a static library rooted at the source tree.
function(sws_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE sws_warnings)
endfunction()

# sws_test(NAME SOURCES ... DEPS ...): a GoogleTest executable registered with ctest.
function(sws_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main sws_warnings)
  target_compile_definitions(${name} PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              SWS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

