tenon_add_library(tenon_solver SOURCES
  src/compiled_problem.cpp
  src/diagnosis.cpp
  src/entity.cpp
  src/problem.cpp
  src/relation_cost.cpp
  src/solve.cpp
  src/solver_options.cpp
  src/summary.cpp)
target_link_libraries(tenon_solver PUBLIC tenon_kinematics PRIVATE Ceres::ceres)
