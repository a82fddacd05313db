# The scenario loader under libFuzzer (preset `fuzz`). tools/fuzz.sh runs it for a bounded time on a
# seed corpus made of the bundled scenarios and the bad-scenario fixtures.
add_executable(scenario_fuzzer scenario_fuzzer.cpp)
target_compile_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_libraries(scenario_fuzzer PRIVATE ergopark_core ergopark_options)
