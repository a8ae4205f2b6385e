# Google Benchmark programs of the solver. Run, e.g.:
#   ./tenon_solver_chain_benchmark --benchmark_min_time=1
add_executable(tenon_solver_chain_benchmark chain_benchmark.cpp)
target_link_libraries(tenon_solver_chain_benchmark PRIVATE tenon_solver benchmark::benchmark tenon_warnings)

# Side-by-side comparison with SolveSpace's constraint library (Debian:
# libslvs1-dev), a plain main(): see SLVS.md for the figures. Only built when
# libslvs is found, so the build never depends on it.
find_library(SLVS_LIBRARY slvs)
find_path(SLVS_INCLUDE_DIR slvs.h)
if(SLVS_LIBRARY AND SLVS_INCLUDE_DIR)
  add_executable(tenon_solver_slvs_compare slvs_compare.cpp)
  target_include_directories(tenon_solver_slvs_compare SYSTEM PRIVATE ${SLVS_INCLUDE_DIR})
  target_link_libraries(tenon_solver_slvs_compare PRIVATE tenon_solver ${SLVS_LIBRARY} tenon_warnings)
endif()
