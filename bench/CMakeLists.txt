# Benchmarks (Google Benchmark), apart from the tests: a test never asserts a timing.
#   build/release/bench/ergopark_bench [--benchmark_filter=...]
find_package(benchmark REQUIRED)
add_executable(ergopark_bench ergopark_bench.cpp)
target_link_libraries(ergopark_bench PRIVATE ergopark_core benchmark::benchmark
                      ergopark_options)
target_compile_definitions(ergopark_bench PRIVATE ERGOPARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
