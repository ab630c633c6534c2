# Google Benchmark targets (speed is measured here and by `vsa-sim bench`, never by unit tests).
find_package(benchmark REQUIRED)
add_executable(vsa_core_benchmarks core_benchmarks.cpp)
target_link_libraries(vsa_core_benchmarks PRIVATE vsa::core benchmark::benchmark vsa_warnings)
