# Colour logic (no display needed) and offscreen baselines (under Xvfb: VTK 9.1 renders through X).
add_executable(render_tests LegendTest.cpp LevelOfDetailTest.cpp PointColoringTest.cpp RenderBaselineTest.cpp XDisplayTest.cpp)
target_link_libraries(render_tests PRIVATE lidarscope_render lidarscope_test_support lidarscope_image_comparison GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE LIDARSCOPE_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
lidarscope_warnings(render_tests)
lidarscope_add_display_test(render_tests)
