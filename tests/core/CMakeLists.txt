# Tests mirror core/: tests/core/<folder>/<Unit>Test.cpp, one binary per layer of concern.
add_executable(core_tests
  CoreIsolationTest.cpp
  analysis/SyntheticSurfacesTest.cpp
  classify/EvaluationTest.cpp
  classify/BundledForestTest.cpp
  classify/ForestModelTest.cpp
  classify/GaussianMixtureTest.cpp
  classify/GroupingTest.cpp
  classify/LabelMapTest.cpp
  classify/MixtureClassifierTest.cpp
  classify/RandomForestTest.cpp
  classify/ThresholdClassifierTest.cpp
  classify/TrainingTest.cpp
  cloud/CloudSubsetTest.cpp
  cloud/PointCloudTest.cpp
  cloud/PointFieldTest.cpp
  common/HugePagesTest.cpp
  common/LaneMathTest.cpp
  common/PagePrefaulterTest.cpp
  common/ParallelTest.cpp
  common/TaskContextTest.cpp
  features/ColumnContextTest.cpp
  features/ComponentContextTest.cpp
  batch/TileGridTest.cpp
  batch/ComponentJoinTest.cpp
  objects/ObjectsTest.cpp
  objects/ObstacleMapTest.cpp
  features/EigenFeaturesTest.cpp
  features/SymmetricEigen3Test.cpp
  grid/MomentsTest.cpp
  grid/NeighbourSweepTest.cpp
  grid/RowIndexTest.cpp
  grid/VoxelGridTest.cpp
  index/NearestBlocksTest.cpp
  index/PointHierarchyTest.cpp
  index/PointIndexTest.cpp
  ndt/NdtTest.cpp
  pipeline/ClassificationPipelineTest.cpp
  pipeline/CrossValidationTest.cpp
  pipeline/FeatureExportTest.cpp
  pipeline/TiledRunTest.cpp
  playback/PlaybackTest.cpp
  scale/PredictedErrorRefinementTest.cpp
  scale/ScaleSelectionTest.cpp
  support/MomentKernelsTest.cpp
  support/ScanRuleTest.cpp
  support/SupportMethodTest.cpp
  support/SupportSumsTest.cpp
  support/StreamingSupportTest.cpp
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
# The compiler enforces the layering: core/support's include roots reach core/grid but neither
# core/analysis (above it) nor ui/.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/support_include_roots.txt
     CONTENT "$<JOIN:$<TARGET_PROPERTY:lidarscope_core_support,INCLUDE_DIRECTORIES>,\n>\n")
foreach(probe IN ITEMS "core/grid/VoxelGrid.h:pass:ReachesItsDependencies"
                       "core/analysis/CubeVsSphere.h:missing:CannotReachALayerAbove"
                       "ui/MainWindow.h:missing:CannotReachTheWindow")
  string(REPLACE ":" ";" probe "${probe}")
  list(GET probe 0 header)
  list(GET probe 1 expect)
  list(GET probe 2 name)
  add_test(NAME CoreLayers.Support${name}
           COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
                   -DINCLUDES_FILE=${CMAKE_CURRENT_BINARY_DIR}/support_include_roots.txt
                   -DHEADER=${header} -DEXPECT=${expect} -P ${CMAKE_CURRENT_SOURCE_DIR}/CompileProbe.cmake)
endforeach()
target_compile_definitions(core_tests PRIVATE
  LIDARSCOPE_CORE_DIR="${PROJECT_SOURCE_DIR}/core"
  LIDARSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  LIDARSCOPE_CORE_LINKS="${CMAKE_CURRENT_BINARY_DIR}/core_link_libraries.txt")
lidarscope_warnings(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The readers and writers (core/io), against files from other projects and hostile ones.
add_executable(io_tests
  io/BadInputTest.cpp
  io/LazTest.cpp
  io/LzfTest.cpp
  io/RoundTripTest.cpp
  io/SharedDataTest.cpp
)
target_link_libraries(io_tests PRIVATE lidarscope_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(io_tests PRIVATE LIDARSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lidarscope_warnings(io_tests)
gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 60)
