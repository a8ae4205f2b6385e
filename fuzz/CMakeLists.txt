# libFuzzer targets (clang): the workspace loader and the task language.
foreach(target loader tasks)
  add_executable(tenon_fuzz_${target} ${target}_fuzzer.cpp)
  target_link_libraries(tenon_fuzz_${target} PRIVATE tenon_workspace)
  target_link_options(tenon_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
