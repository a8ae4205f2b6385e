# Composes the engines: each step of a plan executed on the solid model
# (operation -> spatial relations -> poses -> accessibility checks), and the
# answerer and validator that give the planner the geometry.
tenon_add_library(tenon_assembly SOURCES src/geometric_model.cpp src/relation_compiler.cpp)
target_link_libraries(tenon_assembly PUBLIC tenon_planner tenon_geometry tenon_solver tenon_workspace)
