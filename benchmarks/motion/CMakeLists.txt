# Path planning on randomised cluttered tables (issue 11), a plain main():
# see the "Robot paths" section of benchmarks/README.md.
add_executable(tenon_motion_path_benchmark path_benchmark.cpp)
target_link_libraries(tenon_motion_path_benchmark PRIVATE tenon_motion tenon_commands tenon_planner tenon_workspace tenon_warnings)
