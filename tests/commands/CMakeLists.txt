tenon_add_test(commands_test SOURCES refine_test.cpp whitney_test.cpp LIBS tenon_commands tenon_planner tenon_workspace)
# The fingers' clearance checked with FCL, independently of commands' own test.
find_package(fcl 0.7 REQUIRED)
tenon_add_test(commands_clearance_test SOURCES clearance_test.cpp LIBS tenon_commands tenon_planner tenon_workspace fcl)
