# The core: one static library per folder, each linking only the folders below it, so that the
# layers are the build's (tests/core/CheckLayers.cmake checks every include against them):
#
#   common < cloud < grid, io < index, support < settings, features < classify, scale, ndt
#          < pipeline < analysis, playback, batch, objects < report
#
# lidarscope_core (LidarScope::core) is all of them. Never links Qt or VTK (CoreIsolationTest).
set(LIDARSCOPE_CORE_PARTS "" CACHE INTERNAL "")
set(LIDARSCOPE_CORE_LAYERS "" CACHE INTERNAL "")
function(lidarscope_core_part name)
  cmake_parse_arguments(PART "" "" "SOURCES;DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target lidarscope_core_${name})
  add_library(${target} STATIC ${PART_SOURCES})
  lidarscope_include_root(${target} core/${name})
  list(TRANSFORM PART_DEPENDS PREPEND lidarscope_core_ OUTPUT_VARIABLE depends)
  target_link_libraries(${target} PUBLIC ${depends} ${PART_PUBLIC_LIBS} PRIVATE ${PART_PRIVATE_LIBS})
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core_${name})
  lidarscope_warnings(${target})
  set(LIDARSCOPE_CORE_PARTS ${LIDARSCOPE_CORE_PARTS} ${target} CACHE INTERNAL "")
  string(REPLACE ";" "," depends_text "${PART_DEPENDS}")
  set(LIDARSCOPE_CORE_LAYERS ${LIDARSCOPE_CORE_LAYERS} "${name}:${depends_text}" CACHE INTERNAL "")
endfunction()

lidarscope_core_part(common
  SOURCES
    common/Cpu.cpp
    common/Error.cpp
    common/HugePages.cpp
    common/PagePrefaulter.cpp
    common/Parallel.cpp
    common/ParsePoint.cpp
    common/Resources.cpp
    common/TaskContext.cpp
    common/Quantiles.cpp
    common/MemoryAvailable.cpp
  PUBLIC_LIBS Eigen3::Eigen TBB::tbb Threads::Threads
)
lidarscope_core_part(cloud
  SOURCES
    cloud/ScalarType.cpp
    cloud/CloudSubset.cpp
    cloud/PointField.cpp
    cloud/PointCloud.cpp
  DEPENDS common
)
lidarscope_core_part(grid
  SOURCES
    grid/FixedMoments.cpp
    grid/NeighbourSweep.cpp
    grid/Moments.cpp
    grid/RadixSort.cpp
    grid/RowIndex.cpp
    grid/VoxelGrid.cpp
  DEPENDS cloud
  PUBLIC_LIBS absl::flat_hash_map absl::inlined_vector
)
lidarscope_core_part(io
  SOURCES
    io/AtomicFile.cpp
    io/CloudFormat.cpp
    io/CloudExport.cpp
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
  DEPENDS cloud
  PRIVATE_LIBS nlohmann_json::nlohmann_json PROJ::proj
)
lidarscope_core_part(index
  SOURCES
    index/DetailSelection.cpp
    index/NearestBlocks.cpp
    index/PointHierarchy.cpp
    index/PointIndex.cpp
  DEPENDS grid
  PUBLIC_LIBS nanoflann::nanoflann
)
lidarscope_core_part(support
  SOURCES
    support/DirectSupport.cpp
    support/FastSupport.cpp
    support/MomentKernels.cpp
    support/SupportTiming.cpp
    support/ScanOrder.cpp
    support/ScanSupport.cpp
    support/IncrementalSupport.cpp
    support/StreamingSupport.cpp
    support/SupportMethod.cpp
    support/SupportSums.cpp
  DEPENDS grid
)
lidarscope_core_part(settings
  SOURCES
    settings/AnalysisSettings.cpp
  DEPENDS support
)
lidarscope_core_part(features
  SOURCES
    features/EigenFeatures.cpp
    features/SymmetricEigen3.cpp
    features/SymmetricEigen3Avx2.cpp
    features/ColumnContext.cpp
    features/ComponentContext.cpp
    features/FeatureFields.cpp
  DEPENDS support
)
lidarscope_core_part(classify
  SOURCES
    classify/ClassifierModel.cpp
    classify/Evaluation.cpp
    classify/ForestModel.cpp
    classify/ForestTraining.cpp
    classify/GaussianMixture.cpp
    classify/MixtureAvx2.cpp
    classify/Grouping.cpp
    classify/LabelMap.cpp
    classify/MixtureClassifier.cpp
    classify/ModelFeatures.cpp
    classify/ModelFile.cpp
    classify/RandomForest.cpp
    classify/ThresholdClassifier.cpp
    classify/Training.cpp
    classify/VoxelClasses.cpp
  DEPENDS features io settings
  PRIVATE_LIBS nlohmann_json::nlohmann_json ${OPENCV_ML_LIBRARY} ${OPENCV_CORE_LIBRARY}
)
lidarscope_core_part(scale
  SOURCES
    scale/MitraRadius.cpp
    scale/PredictedErrorRefinement.cpp
    scale/RadiusShells.cpp
    scale/ScaleSelection.cpp
    scale/SortedNeighbourhood.cpp
  DEPENDS features index
)
lidarscope_core_part(ndt
  SOURCES
    ndt/NdtCell.cpp
    ndt/NdtGrid.cpp
    ndt/NdtOctree.cpp
    ndt/OccupancyEvaluation.cpp
    ndt/OccupancyModel.cpp
    ndt/OctomapOccupancy.cpp
  DEPENDS grid
  PRIVATE_LIBS ${OCTOMAP_LIBRARIES}
)
lidarscope_core_part(pipeline
  SOURCES
    pipeline/ClassificationPipeline.cpp
    pipeline/CrossValidation.cpp
    pipeline/FeaturePipeline.cpp
    pipeline/TiledRun.cpp
  DEPENDS classify
)
lidarscope_core_part(batch
  SOURCES
    batch/TileGrid.cpp
    batch/TileManifest.cpp
    batch/ComponentJoin.cpp
    batch/TileSpool.cpp
  DEPENDS pipeline
  PRIVATE_LIBS nlohmann_json::nlohmann_json
)
lidarscope_core_part(analysis
  SOURCES
    analysis/CubeVsSphere.cpp
    analysis/NormalError.cpp
    analysis/SyntheticSurfaces.cpp
  DEPENDS pipeline index
)
lidarscope_core_part(playback
  SOURCES
    playback/Playback.cpp
    playback/SustainableRate.cpp
    playback/StreamingClassifier.cpp
  DEPENDS pipeline
)
lidarscope_core_part(objects
  SOURCES
    objects/GroundRaster.cpp
    objects/ModelFitting.cpp
    objects/ObjectExport.cpp
    objects/ObjectScoring.cpp
    objects/Objects.cpp
    objects/ObstacleMap.cpp
    objects/WireCurve.cpp
  DEPENDS pipeline index
  PRIVATE_LIBS nlohmann_json::nlohmann_json PNG::PNG ${OCTOMAP_LIBRARIES} ${PCL_SEGMENTATION_LIBRARY}
               ${PCL_SAMPLE_CONSENSUS_LIBRARY} ${PCL_COMMON_LIBRARY}
)
lidarscope_core_part(report
  SOURCES
    report/ReportTables.cpp
  DEPENDS ndt playback scale
)
target_include_directories(lidarscope_core_ndt SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_include_directories(lidarscope_core_classify SYSTEM PRIVATE ${OPENCV_ML_INCLUDE_DIR})
target_include_directories(lidarscope_core_objects SYSTEM PRIVATE ${PCL_INCLUDE_DIR}
                                                                   ${OCTOMAP_INCLUDE_DIRS})

add_library(lidarscope_core INTERFACE)
target_link_libraries(lidarscope_core INTERFACE ${LIDARSCOPE_CORE_PARTS})
# The name another project uses (find_package(LidarScope) exports the same).
set_target_properties(lidarscope_core PROPERTIES EXPORT_NAME core)
add_library(LidarScope::core ALIAS lidarscope_core)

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
