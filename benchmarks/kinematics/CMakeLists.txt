# Benchmark programs of the arm kinematics. Run, e.g.:
#   ./tenon_kinematics_ik_benchmark --benchmark_min_time=0.2
add_executable(tenon_kinematics_ik_benchmark ik_benchmark.cpp)
target_include_directories(tenon_kinematics_ik_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
target_link_libraries(tenon_kinematics_ik_benchmark PRIVATE tenon_kinematics benchmark::benchmark tenon_warnings)

# Side by side with Orocos KDL's numerical inverse kinematics (Debian:
# liborocos-kdl-dev), a plain main(): see the "Arm kinematics" section of
# benchmarks/README.md. Only built when KDL is found, so the build never
# depends on it.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_executable(tenon_kinematics_kdl_compare kdl_compare.cpp)
  target_include_directories(tenon_kinematics_kdl_compare PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
  target_include_directories(tenon_kinematics_kdl_compare SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(tenon_kinematics_kdl_compare PRIVATE tenon_kinematics ${orocos_kdl_LIBRARIES} tenon_warnings)
else()
  message(STATUS "Orocos KDL not found: tenon_kinematics_kdl_compare is not built")
endif()
