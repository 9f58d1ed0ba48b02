# Fuzz targets (clang's libFuzzer); configure with the "fuzz" preset.
add_executable(fpi_fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fpi_fuzz_scenario PRIVATE fpi_core)
target_compile_options(fpi_fuzz_scenario PRIVATE -fsanitize=fuzzer)
target_link_options(fpi_fuzz_scenario PRIVATE -fsanitize=fuzzer)
