find_package(benchmark REQUIRED)
add_executable(cirrt_perf perf_primitive.cpp perf_collision.cpp)
target_link_libraries(cirrt_perf PRIVATE cirrt::cirrt benchmark::benchmark benchmark::benchmark_main)
target_compile_options(cirrt_perf PRIVATE ${CIRRT_WARNINGS})
