# The `tenon` command: argument parsing and printing; nothing links it.
add_executable(tenon main.cpp input.cpp validate.cpp plan.cpp solve.cpp access.cpp execute.cpp)
target_link_libraries(tenon PRIVATE tenon_execution tenon_commands tenon_assembly tenon_planner tenon_solver tenon_workspace
                      nlohmann_json::nlohmann_json CLI11::CLI11 glog::glog tenon_warnings)
target_compile_definitions(tenon PRIVATE TENON_VERSION="${PROJECT_VERSION}")
install(TARGETS tenon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
