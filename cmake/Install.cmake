# Installed layout (FHS): bin/ the three executables; share/lidarscope/{resources,samples} what they
# load (found relative to the executable, core/common/Resources); share/doc/lidarscope the docs;
# lib/ and include/lidarscope/ the core library with its CMake package (find_package(LidarScope),
# target LidarScope::core). CPack makes the same tree into a .deb (scripts/package-test.sh).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LIDARSCOPE_DATA_DIR ${CMAKE_INSTALL_DATADIR}/lidarscope)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${LIDARSCOPE_DATA_DIR}/resources
        COMPONENT runtime PATTERN README.md EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/ DESTINATION ${LIDARSCOPE_DATA_DIR}/samples
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/user-guide.md
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/lidarscope COMPONENT runtime)

set(lidarscope_programs lidarscope-cli)
if(LIDARSCOPE_BUILD_UI)
  list(APPEND lidarscope_programs lidarscope lidarscope-render)
endif()
install(TARGETS ${lidarscope_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The core as a library another project links: headers keep their core/... paths.
install(TARGETS lidarscope_core ${LIDARSCOPE_CORE_PARTS} EXPORT LidarScopeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lidarscope)
# The public headers; detail/ folders hold implementation types no public header includes.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lidarscope
        COMPONENT development FILES_MATCHING PATTERN "*.h" PATTERN "detail" EXCLUDE)
install(EXPORT LidarScopeTargets NAMESPACE LidarScope:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LidarScope
        COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LidarScopeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/LidarScopeConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LidarScope)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LidarScopeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/LidarScopeConfig.cmake ${PROJECT_BINARY_DIR}/LidarScopeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LidarScope COMPONENT development)

# Two Debian packages, as Debian splits a library: lidarscope (the programs, resources, samples,
# docs) and lidarscope-dev (the core's headers, static library and CMake package). The programs'
# dependencies come from the binaries (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lidarscope)
set(CPACK_PACKAGE_VENDOR "LidarScope")
set(CPACK_PACKAGE_CONTACT "LidarScope developers <lidarscope@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Look inside lidar point clouds: local geometry, classes, scales and NDT maps")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME lidarscope)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# The CRS database PROJ reads at run time is a data package, which shlibdeps cannot see.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "proj-data")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME lidarscope-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "libeigen3-dev, libabsl-dev, libtbb-dev, nlohmann-json3-dev, libnanoflann-dev, libproj-dev, liboctomap-dev, libopencv-ml-dev, libpcl-dev, libpng-dev")
include(CPack)
