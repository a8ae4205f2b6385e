tenon_add_library(tenon_solver SOURCES src/solver_placeholder.cpp)
target_link_libraries(tenon_solver PUBLIC tenon_kinematics PRIVATE Ceres::ceres)
