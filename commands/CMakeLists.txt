# The robot's commands of a plan (sections 3.3 and 4.7 of the paper): each
# step refined to its spatial-relationship subgoals, solved into the moving
# part's pose, then turned into grasp, reorientation and manipulation commands.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED nlopt)
tenon_add_library(tenon_commands SOURCES src/refine.cpp src/grasp.cpp src/whitney.cpp src/json.cpp src/validator.cpp src/clearance.cpp)
target_link_libraries(tenon_commands PUBLIC tenon_assembly tenon_geometry tenon_solver tenon_workspace tenon_planner
                      PRIVATE nlohmann_json::nlohmann_json ${NLOPT_LIBRARIES})
target_include_directories(tenon_commands PRIVATE ${NLOPT_INCLUDE_DIRS})
