add_executable(io_tests
  BadInputTest.cpp
  CliTest.cpp
  LazTest.cpp
  LzfTest.cpp
  RoundTripTest.cpp
  SharedDataTest.cpp
)
target_link_libraries(io_tests PRIVATE lidarscope_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(io_tests PRIVATE LIDARSCOPE_CLI_PATH="$<TARGET_FILE:lidarscope-cli>"
                           LIDARSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(io_tests lidarscope-cli)
if(LIDARSCOPE_BUILD_UI)
  target_compile_definitions(io_tests PRIVATE LIDARSCOPE_CLI_HAS_RENDER=1)
endif()
lidarscope_warnings(io_tests)
gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 60)
