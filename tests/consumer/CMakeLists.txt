# A tiny outside project: finds the installed cirrt and links cirrt::cirrt, as an OMPL application would.
cmake_minimum_required(VERSION 3.16)
project(cirrt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cirrt REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cirrt::cirrt)
