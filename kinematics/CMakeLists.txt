tenon_add_library(tenon_kinematics SOURCES src/geometry.cpp)
target_link_libraries(tenon_kinematics PUBLIC Eigen3::Eigen)
