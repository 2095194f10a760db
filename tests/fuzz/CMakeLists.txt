# libFuzzer harness of every cloud reader (clang: scripts/fuzz.sh builds and runs it).
add_executable(fuzz_readers FuzzReaders.cpp)
target_link_libraries(fuzz_readers PRIVATE lidarscope_core)
target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
# The core itself carries the sanitizers too, so a bad read inside a reader is caught.
foreach(part IN LISTS LIDARSCOPE_CORE_PARTS)
  target_compile_options(${part} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endforeach()
