# Every third-party dependency, found once. Packages come from Debian 12 (scripts/setup.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
# PCL: only the components the segmentation uses; without VTK disabled the generate step fails
# on VTK/MPI (DESIGN.md). Code including PCL headers lives in stack/perception's few PCL files.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search sample_consensus segmentation)

find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_library(sws_osmesa INTERFACE)
target_include_directories(sws_osmesa SYSTEM INTERFACE ${OSMESA_INCLUDE_DIR})
target_link_libraries(sws_osmesa INTERFACE ${OSMESA_LIBRARY})

add_library(sws_geographiclib INTERFACE)
target_include_directories(sws_geographiclib SYSTEM INTERFACE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(sws_geographiclib INTERFACE ${GeographicLib_LIBRARIES})
