# Google Benchmark executables: built with the project, never run as CTest tests.
find_package(benchmark REQUIRED)
add_executable(bench_measures bench_measures.cpp)
target_link_libraries(bench_measures PRIVATE swaylab_core benchmark::benchmark)
add_executable(bench_devices bench_devices.cpp)
target_link_libraries(bench_devices PRIVATE swaylab_devices benchmark::benchmark)
