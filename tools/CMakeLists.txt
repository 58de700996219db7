# Command-line tools, installed with the library.
add_executable(cirrt_plan cirrt_plan.cpp)
target_link_libraries(cirrt_plan PRIVATE cirrt::cirrt)
target_compile_options(cirrt_plan PRIVATE ${CIRRT_WARNINGS})
target_compile_definitions(cirrt_plan PRIVATE CIRRT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/demos/plot_plan.py")
install(TARGETS cirrt_plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
