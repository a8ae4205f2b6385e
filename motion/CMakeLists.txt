# The robot's motions (issue 11): the arm of the workspace's `robot`
# section, the reachability of each step's grasp, collision-free joint-space
# paths (OMPL) checked against the parts and the table (FCL), and the parts
# that block a step when no path is found. OMPL and FCL stay in src/.
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
tenon_add_library(tenon_motion SOURCES src/robot.cpp src/scene.cpp src/path.cpp src/validator.cpp)
target_link_libraries(tenon_motion PUBLIC tenon_commands tenon_assembly tenon_geometry tenon_planner
                      tenon_kinematics tenon_workspace
                      PRIVATE ${OMPL_LIBRARIES} ${FCL_LINK_LIBRARIES})
target_include_directories(tenon_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${FCL_INCLUDE_DIRS})
