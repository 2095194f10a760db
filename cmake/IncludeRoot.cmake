# Each library's include root holds its own folder only: build/include-roots/<target>/<folder>, a
# link to the source folder. A target sees its own root and those of what it links, so an include
# of a folder it does not depend on fails to compile (core/support cannot include core/analysis,
# the core cannot include ui/). Includes keep their full paths ("core/support/SupportSums.h").
function(lidarscope_include_root target folder)
  set(root ${PROJECT_BINARY_DIR}/include-roots/${target})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
endfunction()
