find_package(CLI11 REQUIRED)

add_executable(lidarscope-cli
  cli/main.cpp
  cli/CliSupport.cpp
  cli/InfoCommand.cpp
  cli/ConvertCommand.cpp
  cli/FeaturesCommand.cpp
  cli/BenchSupportCommand.cpp
  cli/CompareSupportCommand.cpp
)
target_link_libraries(lidarscope-cli PRIVATE lidarscope_core CLI11::CLI11 nlohmann_json::nlohmann_json)
lidarscope_warnings(lidarscope-cli)
