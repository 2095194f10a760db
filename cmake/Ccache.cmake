# Use ccache when it is installed: rebuilds after a clean checkout (CI) then cost seconds.
find_program(LIDARSCOPE_CCACHE ccache)
if(LIDARSCOPE_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${LIDARSCOPE_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${LIDARSCOPE_CCACHE})
endif()
