# lidarscope_warnings(target): the project's warning set, errors under LIDARSCOPE_STRICT.
function(lidarscope_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wformat=2
    -Wimplicit-fallthrough)
  if(LIDARSCOPE_STRICT)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
