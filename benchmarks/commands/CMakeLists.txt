# Issue 10 item 8: the commands of a plan, and the grasp optimiser against a grid.
add_executable(commands_bench commands_bench.cpp)
target_link_libraries(commands_bench PRIVATE tenon_commands tenon_planner tenon_instances tenon_workspace benchmark::benchmark tenon_warnings)
target_compile_definitions(commands_bench PRIVATE TENON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The same comparison on every step of several instances (a table).
add_executable(grasp_search grasp_search.cpp)
target_link_libraries(grasp_search PRIVATE tenon_commands tenon_planner tenon_instances tenon_workspace tenon_warnings)
target_compile_definitions(grasp_search PRIVATE TENON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
