# The random-instance generators, shared by the tests and the benchmarks.
add_library(tenon_instances STATIC instances.cpp)
target_include_directories(tenon_instances PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tenon_instances PUBLIC tenon_workspace PRIVATE tenon_warnings)

if(TENON_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(planner_bench planner_bench.cpp)
  target_link_libraries(planner_bench PRIVATE tenon_planner tenon_instances tenon_workspace benchmark::benchmark tenon_warnings)
  target_compile_definitions(planner_bench PRIVATE TENON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(dir solver geometry commands execution)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
  add_subdirectory(kinematics)
  add_subdirectory(motion)
endif()

# The loading benchmark's input: a large workspace written by the instance
# generator (README.md, "Loading a large workspace"); bench.sh runs it.
add_executable(tenon_make_workspace loader/make_workspace.cpp)
target_link_libraries(tenon_make_workspace PRIVATE tenon_instances tenon_workspace tenon_warnings)
add_executable(tenon_load_time loader/load_time.cpp)
target_link_libraries(tenon_load_time PRIVATE tenon_workspace tenon_warnings)
