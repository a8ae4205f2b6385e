# libFuzzer targets (clang): the workspace loader, the task language and the
# mesh reader.
foreach(target loader tasks)
  add_executable(tenon_fuzz_${target} ${target}_fuzzer.cpp)
  target_link_libraries(tenon_fuzz_${target} PRIVATE tenon_workspace)
  target_link_options(tenon_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(tenon_fuzz_mesh mesh_fuzzer.cpp)
target_link_libraries(tenon_fuzz_mesh PRIVATE tenon_geometry)
target_link_options(tenon_fuzz_mesh PRIVATE -fsanitize=fuzzer)
