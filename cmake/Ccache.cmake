# Use ccache when it is installed: rebuilds after a clean checkout (CI) then cost seconds. Paths
# under the source tree are hashed relative to it (CCACHE_BASEDIR, and no working directory in
# the hash), so a checkout in another folder hits the same cache; -I paths of the include roots
# are absolute and would otherwise miss.
find_program(LIDARSCOPE_CCACHE ccache)
if(LIDARSCOPE_CCACHE)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
               ${LIDARSCOPE_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()
