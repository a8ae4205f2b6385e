# A project outside Tenon that uses the installed package.
cmake_minimum_required(VERSION 3.25)
project(tenon_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tenon REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tenon::tenon_planner tenon::tenon_workspace)
