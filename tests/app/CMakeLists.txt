# lidarscope-cli as a user runs it (app/cli): exit codes, one-line errors, the JSON contract.
add_executable(app_tests CliTest.cpp ObjectsCliTest.cpp TileCliTest.cpp)
target_link_libraries(app_tests PRIVATE lidarscope_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(app_tests PRIVATE LIDARSCOPE_CLI_PATH="$<TARGET_FILE:lidarscope-cli>"
                           LIDARSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tests lidarscope-cli)
if(LIDARSCOPE_BUILD_UI)
  target_compile_definitions(app_tests PRIVATE LIDARSCOPE_CLI_HAS_RENDER=1)
endif()
lidarscope_warnings(app_tests)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
