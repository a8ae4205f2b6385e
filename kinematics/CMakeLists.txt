# Spatial types (poses, axes, planes) on Eigen, and the robot's kinematics.
tenon_add_library(tenon_kinematics SOURCES src/spatial.cpp src/spatial_relation.cpp)
target_link_libraries(tenon_kinematics PUBLIC Eigen3::Eigen tenon_core)
