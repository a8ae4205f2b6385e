# The geometry of the subassembly (CGAL, FCL), behind a plain interface.
include(src/geometry/geometry.cmake)

# The strategic planner: goal network, rulebase, search.
tenon_add_library(tenon_planner SOURCES
  src/database.cpp src/rules.cpp src/planner.cpp src/search.cpp src/geometric_model.cpp)
target_link_libraries(tenon_planner PUBLIC tenon_workspace tenon_solver tenon_geometry)
