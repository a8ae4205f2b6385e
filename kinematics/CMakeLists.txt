tenon_add_library(tenon_kinematics SOURCES
  src/geometry.cpp
  src/serial_arm.cpp
  src/builtin_arms.cpp
  src/damped_least_squares.cpp
  src/inverse_kinematics.cpp)
target_link_libraries(tenon_kinematics PUBLIC Eigen3::Eigen)
