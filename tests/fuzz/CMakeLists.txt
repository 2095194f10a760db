# libFuzzer harness of every cloud reader (clang: scripts/fuzz.sh builds and runs it).
add_executable(fuzz_readers FuzzReaders.cpp)
target_link_libraries(fuzz_readers PRIVATE lidarscope_core)
target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
# The core itself carries the sanitizers too, so a bad read inside a reader is caught.
target_compile_options(lidarscope_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
