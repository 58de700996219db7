add_executable(primitive_demo primitive_demo.cpp)
target_link_libraries(primitive_demo PRIVATE cirrt::cirrt)
target_compile_options(primitive_demo PRIVATE ${CIRRT_WARNINGS})
