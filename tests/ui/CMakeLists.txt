add_executable(ui_tests UiTestMain.cpp WindowTestSupport.cpp MainWindowTest.cpp AnalysisViewsTest.cpp BigCloudWindowTest.cpp PlotTest.cpp
                        WindowLayoutTest.cpp ViewToolsTest.cpp FramesTest.cpp ObjectsWindowTest.cpp)
target_link_libraries(ui_tests PRIVATE lidarscope_ui lidarscope_test_support lidarscope_image_comparison GTest::gtest)
target_compile_definitions(ui_tests PRIVATE LIDARSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            LIDARSCOPE_PLOT_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
lidarscope_warnings(ui_tests)
lidarscope_add_display_test(ui_tests)
add_subdirectory(render)
