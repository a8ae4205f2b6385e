# Spatial types (poses, axes, planes, the spatial-relation vocabulary) on
# Eigen, and the robot's kinematics (DH arms, FK, Jacobian, IK).
tenon_add_library(tenon_kinematics SOURCES
  src/spatial.cpp
  src/spatial_relation.cpp
  src/serial_arm.cpp
  src/builtin_arms.cpp
  src/damped_least_squares.cpp
  src/inverse_kinematics.cpp)
target_link_libraries(tenon_kinematics PUBLIC Eigen3::Eigen tenon_core)
