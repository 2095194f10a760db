# lidarscope_core: the engine. Never links Qt or VTK (tests/core/CoreIsolationTest checks).
add_library(lidarscope_core STATIC
  common/Cpu.cpp
  common/Error.cpp
  common/HugePages.cpp
  common/PagePrefaulter.cpp
  common/Parallel.cpp
  common/ParsePoint.cpp
  common/Resources.cpp
  common/TaskContext.cpp
  classify/Evaluation.cpp
  classify/GaussianMixture.cpp
  classify/MixtureAvx2.cpp
  classify/Grouping.cpp
  classify/LabelMap.cpp
  classify/MixtureClassifier.cpp
  classify/ModelFeatures.cpp
  classify/ThresholdClassifier.cpp
  classify/Training.cpp
  classify/VoxelClasses.cpp
  cloud/ScalarType.cpp
  cloud/PointField.cpp
  cloud/PointCloud.cpp
  io/AtomicFile.cpp
  io/CloudFormat.cpp
  io/CloudIo.cpp
  io/CoordinateSystem.cpp
  io/LasClasses.cpp
  io/LasReader.cpp
  io/LasWriter.cpp
  io/laz/ArithmeticModel.cpp
  io/laz/ChunkCodec.cpp
  io/laz/Companion14Codecs.cpp
  io/laz/GpsTimeCodec.cpp
  io/laz/IntegerCoder.cpp
  io/laz/LaszipVlr.cpp
  io/laz/LazPointData.cpp
  io/laz/Point10Codec.cpp
  io/laz/Point14Codec.cpp
  io/laz/Pointwise10V1Codecs.cpp
  io/Lzf.cpp
  io/MappedFile.cpp
  io/PcdReader.cpp
  io/PcdWriter.cpp
  io/PlyReader.cpp
  io/PlyWriter.cpp
  io/RawFloatReader.cpp
  io/ReaderSupport.cpp
  io/TextReader.cpp
  io/TextWriter.cpp
  analysis/CubeVsSphere.cpp
  analysis/NormalError.cpp
  analysis/Quantiles.cpp
  analysis/SyntheticSurfaces.cpp
  features/EigenFeatures.cpp
  features/SymmetricEigen3.cpp
  features/SymmetricEigen3Avx2.cpp
  features/FeatureFields.cpp
  grid/FixedMoments.cpp
  grid/Moments.cpp
  grid/RadixSort.cpp
  grid/RowIndex.cpp
  grid/VoxelGrid.cpp
  index/NearestBlocks.cpp
  index/PointIndex.cpp
  ndt/NdtCell.cpp
  ndt/NdtGrid.cpp
  ndt/NdtOctree.cpp
  ndt/OccupancyEvaluation.cpp
  ndt/OccupancyModel.cpp
  ndt/OctomapOccupancy.cpp
  pipeline/ClassificationPipeline.cpp
  pipeline/FeaturePipeline.cpp
  playback/Playback.cpp
  playback/SustainableRate.cpp
  playback/StreamingClassifier.cpp
  report/ReportTables.cpp
  scale/MitraRadius.cpp
  scale/PredictedErrorRefinement.cpp
  scale/RadiusShells.cpp
  scale/ScaleSelection.cpp
  scale/SortedNeighbourhood.cpp
  settings/AnalysisSettings.cpp
  support/DirectSupport.cpp
  support/FastSupport.cpp
  support/MomentKernels.cpp
  support/SupportTiming.cpp
  support/ScanOrder.cpp
  support/ScanSupport.cpp
  support/SupportMethod.cpp
  support/SupportSums.cpp
)
target_include_directories(lidarscope_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# The name another project uses (find_package(LidarScope) exports the same).
set_target_properties(lidarscope_core PROPERTIES EXPORT_NAME core)
add_library(LidarScope::core ALIAS lidarscope_core)
target_link_libraries(lidarscope_core PUBLIC Eigen3::Eigen absl::flat_hash_map TBB::tbb Threads::Threads
                      PRIVATE nanoflann::nanoflann nlohmann_json::nlohmann_json PROJ::proj ${OCTOMAP_LIBRARIES})
target_include_directories(lidarscope_core SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_features(lidarscope_core PUBLIC cxx_std_17)
set_target_properties(lidarscope_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
lidarscope_warnings(lidarscope_core)

# The four-lane eigen solver and mixture distances: AVX2 only in these files, chosen at run time
# (no FMA: products are rounded as in the scalar path, so both give the same bits).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(features/SymmetricEigen3Avx2.cpp classify/MixtureAvx2.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
  # cpuHasAvx2() answers true only where these files were built for AVX2.
  set_source_files_properties(common/Cpu.cpp PROPERTIES COMPILE_DEFINITIONS LIDARSCOPE_AVX2_FILES=1)
endif()
set_source_files_properties(common/Resources.cpp PROPERTIES COMPILE_DEFINITIONS
                            LIDARSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
