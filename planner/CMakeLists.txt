# The strategic planner: goal network, rulebase, heuristics, propagation and
# search. It asks questions and validates plans through interfaces; no CGAL,
# Ceres or FCL.
tenon_add_library(tenon_planner SOURCES src/database.cpp src/rules.cpp src/planner.cpp src/refine.cpp src/presenter.cpp src/profiles.cpp
                  src/search.cpp src/pair_views.cpp)
target_link_libraries(tenon_planner PUBLIC tenon_workspace)
