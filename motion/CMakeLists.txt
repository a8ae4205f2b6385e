# The robot's motions (issue 11): the arm of the workspace's `robot`
# section, the reachability of each step's grasp, collision-free joint-space
# paths (OMPL) checked against the parts and the table (FCL), and the parts
# that block a step when no path is found. OMPL and FCL stay in src/.
find_package(ompl REQUIRED)
# Debian's omplConfig appends Boost's development symlinks (libboost_*.so),
# which the runtime packages do not ship; libompl.so (the cached value)
# carries its own run-time dependencies.
set(TENON_OMPL_LIBRARY $CACHE{OMPL_LIBRARIES})
find_package(PkgConfig REQUIRED)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
tenon_add_library(tenon_motion SOURCES src/robot.cpp src/scene.cpp src/path.cpp src/validator.cpp src/json.cpp)
target_link_libraries(tenon_motion PUBLIC tenon_commands tenon_assembly tenon_geometry tenon_planner
                      tenon_kinematics tenon_workspace
                      PRIVATE ${TENON_OMPL_LIBRARY} ${FCL_LINK_LIBRARIES} nlohmann_json::nlohmann_json)
target_include_directories(tenon_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${FCL_INCLUDE_DIRS})
