# Google Benchmark programs of the solver. Run, e.g.:
#   ./tenon_solver_chain_benchmark --benchmark_min_time=1
add_executable(tenon_solver_chain_benchmark chain_benchmark.cpp)
target_link_libraries(tenon_solver_chain_benchmark PRIVATE tenon_solver benchmark::benchmark tenon_warnings)
