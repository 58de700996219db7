# A tiny outside project: finds the installed cirrt and links cirrt::cirrt, as an OMPL application would.
cmake_minimum_required(VERSION 3.16)
project(cirrt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cirrt REQUIRED)
# the OMPL that cirrt's package config found for this project (run.sh compares it with the build's)
message(STATUS "cirrt consumer: ompl_DIR=${ompl_DIR} ompl_VERSION=${ompl_VERSION}")
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cirrt::cirrt)

# The README's C++ example, extracted by run.sh, must compile and run against the installed tree too.
if(CIRRT_README_EXAMPLE)
    add_executable(readme_example ${CIRRT_README_EXAMPLE})
    target_link_libraries(readme_example PRIVATE cirrt::cirrt)
endif()
