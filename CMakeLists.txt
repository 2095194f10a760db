cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK 9.1 CMake config needs it (the GUI links VTK).
project(LidarScope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIDARSCOPE_STRICT "Treat warnings as errors" OFF)
option(LIDARSCOPE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LIDARSCOPE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(LIDARSCOPE_BUILD_FUZZERS "Build libFuzzer harnesses (clang only)" OFF)
option(LIDARSCOPE_BUILD_UI "Build the Qt/VTK application and the render command" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Ccache)
include(Warnings)
include(IncludeRoot)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(absl REQUIRED)
find_package(TBB REQUIRED)
find_package(octomap REQUIRED)
# The obstacle map's image (core/objects/ObstacleMap): the core cannot use Qt's or VTK's writers.
find_package(PNG REQUIRED)
find_package(nanoflann REQUIRED)
# Coordinate reference systems (EPSG codes to WKT) for LAS/LAZ output.
find_package(PROJ REQUIRED CONFIG)
find_package(Threads REQUIRED)
# OpenCV's ml module (the random forest): Debian's libopencv-ml-dev ships no CMake config of its
# own (that comes with libopencv-dev, all of OpenCV), so its header and two libraries are found.
find_path(OPENCV_ML_INCLUDE_DIR opencv2/ml.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_ML_LIBRARY opencv_ml REQUIRED)
# PCL's model fitting (core/objects): its sample consensus and segmentation libraries only, found
# by hand: PCLConfig.cmake would look for all of PCL's dependencies (Boost, FLANN, OpenNI, VTK).
find_path(PCL_INCLUDE_DIR pcl/segmentation/sac_segmentation.h PATH_SUFFIXES pcl-1.13 REQUIRED)
find_library(PCL_COMMON_LIBRARY pcl_common REQUIRED)
find_library(PCL_SAMPLE_CONSENSUS_LIBRARY pcl_sample_consensus REQUIRED)
find_library(PCL_SEGMENTATION_LIBRARY pcl_segmentation REQUIRED)

add_subdirectory(core)
if(LIDARSCOPE_BUILD_FUZZERS)
  set(LIDARSCOPE_BUILD_UI OFF)
endif()
if(LIDARSCOPE_BUILD_UI)
  # Only the VTK modules the view needs: Debian's full VTK pulls in far more.
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources IOImage
               InteractionStyle RenderingAnnotation RenderingCore RenderingFreeType RenderingOpenGL2
               RenderingUI GUISupportQt)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent Charts Svg Test)
  add_subdirectory(ui)
endif()
if(NOT LIDARSCOPE_BUILD_FUZZERS)
  add_subdirectory(app)
endif()

if(NOT LIDARSCOPE_BUILD_FUZZERS)
  include(Install)
endif()

if(LIDARSCOPE_BUILD_TESTS OR LIDARSCOPE_BUILD_BENCHMARKS OR LIDARSCOPE_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests)
endif()
