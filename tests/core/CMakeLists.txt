add_executable(core_tests
  ClassificationPipelineTest.cpp
  ClassifyTest.cpp
  CoreIsolationTest.cpp
  EigenFeaturesTest.cpp
  HugePagesTest.cpp
  LaneMathTest.cpp
  MomentsTest.cpp
  NearestBlocksTest.cpp
  NdtTest.cpp
  PagePrefaulterTest.cpp
  ParallelTest.cpp
  PlaybackTest.cpp
  RowIndexTest.cpp
  PointIndexTest.cpp
  PredictedErrorRefinementTest.cpp
  ScaleSelectionTest.cpp
  SyntheticSurfacesTest.cpp
  PointCloudTest.cpp
  SupportMethodTest.cpp
  SupportSumsTest.cpp
  MomentKernelsTest.cpp
  SymmetricEigen3Test.cpp
  TaskContextTest.cpp
  VoxelGridTest.cpp
)
target_link_libraries(core_tests PRIVATE lidarscope_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
# What the core libraries link, for CoreIsolationTest (generator expressions resolve at build time).
set(core_links "")
foreach(part IN LISTS LIDARSCOPE_CORE_PARTS)
  string(APPEND core_links "$<TARGET_PROPERTY:${part},LINK_LIBRARIES>\n$<TARGET_PROPERTY:${part},INTERFACE_LINK_LIBRARIES>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/core_link_libraries.txt CONTENT "${core_links}")
# Every core include follows the layering core/CMakeLists.txt declares.
add_test(NAME CoreLayers.EveryIncludeFollowsTheDeclaredDependencies
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core "-DLAYERS=${LIDARSCOPE_CORE_LAYERS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayers.cmake)
target_compile_definitions(core_tests PRIVATE
  LIDARSCOPE_CORE_DIR="${PROJECT_SOURCE_DIR}/core"
  LIDARSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  LIDARSCOPE_CORE_LINKS="${CMAKE_CURRENT_BINARY_DIR}/core_link_libraries.txt")
lidarscope_warnings(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
