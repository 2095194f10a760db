if(LIDARSCOPE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
  return()
endif()
if(LIDARSCOPE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
add_subdirectory(support)
if(LIDARSCOPE_BUILD_TESTS)
  add_subdirectory(core)
  add_subdirectory(app)
  add_subdirectory(batch)
  if(LIDARSCOPE_BUILD_UI)
    # One CTest entry per test case, each run (and listed, when CTest starts) under a private X
    # server (tests/support/with-xvfb.sh: Xvfb with -displayfd, no race for the display number or
    # its readiness) with software GL; serial, since software GL takes both cores.
    find_program(XVFB Xvfb REQUIRED)
    function(lidarscope_add_display_test target)
      set_target_properties(${target} PROPERTIES CROSSCOMPILING_EMULATOR ${PROJECT_SOURCE_DIR}/tests/support/with-xvfb.sh)
      gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
                           PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
                           ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=/tmp")
    endfunction()
    add_subdirectory(ui)
  endif()
endif()
if(LIDARSCOPE_BUILD_TESTS)
  # Another project builds against the installed package and computes features with it.
  add_test(NAME InstalledPackage.ExampleConsumerBuildsAndComputesFeatures
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(InstalledPackage.ExampleConsumerBuildsAndComputesFeatures PROPERTIES
                       TIMEOUT 300 PASS_REGULAR_EXPRESSION "points 112586 defined [0-9]+ surface [1-9]")
endif()
if(LIDARSCOPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
