tenon_add_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE TENON_BINARY="$<TARGET_FILE:tenon>")
add_dependencies(cli_test tenon)
