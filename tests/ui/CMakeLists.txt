add_executable(ui_tests UiTestMain.cpp MainWindowTest.cpp)
target_link_libraries(ui_tests PRIVATE lidarscope_ui lidarscope_test_support GTest::gtest)
lidarscope_warnings(ui_tests)
lidarscope_add_display_test(ui_tests)
