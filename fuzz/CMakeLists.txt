# libFuzzer targets (clang only; see the top-level STEADY_BUILD_FUZZ). Every library is built
# with -fsanitize=fuzzer-no-link,address,undefined; the targets link the fuzzer's main.
add_executable(fuzz_batch fuzz_batch.cpp)
target_link_libraries(fuzz_batch PRIVATE steady_otg_json steady_warnings)
target_link_options(fuzz_batch PRIVATE -fsanitize=fuzzer)
