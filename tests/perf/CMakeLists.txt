find_package(benchmark REQUIRED)
add_executable(cirrt_perf perf_primitive.cpp perf_collision.cpp perf_worlds.cpp perf_planning.cpp)
target_link_libraries(cirrt_perf PRIVATE cirrt::cirrt benchmark::benchmark benchmark::benchmark_main ${OCTOMAP_LIBRARIES})
target_include_directories(cirrt_perf SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_options(cirrt_perf PRIVATE ${CIRRT_WARNINGS})
target_compile_definitions(cirrt_perf PRIVATE CIRRT_BENCHMARK_CONFIGS="${PROJECT_SOURCE_DIR}/benchmark_configs")

# the load benchmark of large worlds (one load per process, for its peak memory): scripts/bench_worlds.py
add_executable(cirrt_world_load cirrt_world_load.cpp)
target_link_libraries(cirrt_world_load PRIVATE cirrt::cirrt ${OCTOMAP_LIBRARIES} ${LIBYAML_LIBRARY})
target_include_directories(cirrt_world_load SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${LIBYAML_INCLUDE_DIR})
target_compile_options(cirrt_world_load PRIVATE ${CIRRT_WARNINGS})
