# Helpers every test and benchmark shares: synthetic clouds from a fixed-seed generator and
# access to ../shared/data.
add_library(lidarscope_test_support STATIC SyntheticClouds.cpp TestData.cpp TiledOakland.cpp)
target_include_directories(lidarscope_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lidarscope_test_support PUBLIC lidarscope_core)
get_filename_component(LIDARSCOPE_SHARED_DATA_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(lidarscope_test_support PRIVATE
  LIDARSCOPE_SHARED_DATA_DIR="${LIDARSCOPE_SHARED_DATA_DEFAULT}"
  LIDARSCOPE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
lidarscope_warnings(lidarscope_test_support)

# The render and plot tests' baseline comparison (a gtest assertion).
if(LIDARSCOPE_BUILD_TESTS)
  add_library(lidarscope_image_comparison STATIC ImageComparison.cpp)
  target_include_directories(lidarscope_image_comparison PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(lidarscope_image_comparison PUBLIC GTest::gtest)
  lidarscope_warnings(lidarscope_image_comparison)
endif()
