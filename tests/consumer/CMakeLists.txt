# A project outside LidarScope that uses its core through the installed CMake package:
# tests/consumer/run.sh installs the build into a scratch prefix and builds this against it.
cmake_minimum_required(VERSION 3.22)
project(LidarScopeConsumer LANGUAGES CXX)
find_package(LidarScope 0.1 REQUIRED)
add_executable(count_surfaces main.cpp)
target_link_libraries(count_surfaces PRIVATE LidarScope::core)
