tenon_add_test(commands_test SOURCES refine_test.cpp whitney_test.cpp LIBS tenon_commands tenon_planner tenon_workspace)
# The fingers' clearance checked with FCL, independently of commands' own test.
find_package(fcl 0.7 REQUIRED)
# Its workspace is the commands benchmarks' (benchmarks/commands/peg_with_post.hpp).
tenon_add_test(commands_clearance_test SOURCES clearance_test.cpp LIBS tenon_commands tenon_planner tenon_workspace fcl)
target_include_directories(commands_clearance_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
# What was left of issue 10: the fingers against the parts' material, the
# keying turn, the reorientation commands of the other relations.
tenon_add_test(commands_more_test SOURCES fingers_keys_test.cpp LIBS tenon_commands tenon_planner tenon_workspace)
# The command's flags (--finger-clearance, --no-finger-clearance); the
# libraries for the shared test header (commands_test_support.hpp).
tenon_add_test(commands_cli_test SOURCES commands_cli_test.cpp LIBS tenon_commands tenon_planner tenon_workspace)
target_compile_definitions(commands_cli_test PRIVATE TENON_BINARY="$<TARGET_FILE:tenon>")
add_dependencies(commands_cli_test tenon)
# The examples' grasps: fingers against the other parts' material, sampled on
# the solid model independently of the optimiser's clearance test.
tenon_add_test(commands_fingers_examples_test SOURCES fingers_examples_test.cpp
               LIBS tenon_commands tenon_planner tenon_assembly tenon_geometry tenon_workspace)
tenon_add_test(refine_incremental_test SOURCES incremental_test.cpp LIBS tenon_commands tenon_planner tenon_workspace tenon_instances)
