tenon_add_test(tenon_solver_relation_cost_test SOURCES relation_cost_test.cpp LIBS tenon_solver Ceres::ceres)
tenon_add_test(tenon_solver_problem_test SOURCES problem_test.cpp LIBS tenon_solver)
tenon_add_test(tenon_solver_solve_test SOURCES solve_test.cpp LIBS tenon_solver)
tenon_add_test(tenon_solver_predicate_test SOURCES predicate_test.cpp LIBS tenon_solver)
tenon_add_test(tenon_solver_cross_check_test SOURCES cross_check_test.cpp LIBS tenon_solver)
tenon_add_test(tenon_solver_diagnosis_test SOURCES diagnosis_test.cpp LIBS tenon_solver Ceres::ceres)
# The loop tests rerun the benchmark's instances (benchmarks/solver/loop_families.hpp).
tenon_add_test(tenon_solver_loops_test SOURCES loops_test.cpp LIBS tenon_solver)
target_include_directories(tenon_solver_loops_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
