tenon_add_test(motion_test SOURCES path_test.cpp LIBS tenon_motion tenon_commands tenon_assembly tenon_planner tenon_workspace)
# `tenon plan --commands` and `tenon path` as users run them.
tenon_add_test(motion_cli_test SOURCES path_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(motion_cli_test PRIVATE TENON_BINARY="$<TARGET_FILE:tenon>")
add_dependencies(motion_cli_test tenon)
