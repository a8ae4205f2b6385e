# Execution (section 4 and figure 4 of the paper): a simulated tactical level
# that runs a plan's commands and reports section 3.3's feedback, faults
# injected into it, and the strategic replanning that repairs the plan.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FYAML REQUIRED libfyaml)
tenon_add_library(tenon_execution SOURCES src/world.cpp src/faults.cpp src/tactical.cpp src/executor.cpp src/report.cpp)
target_link_libraries(tenon_execution PUBLIC tenon_motion tenon_commands tenon_assembly tenon_planner tenon_workspace
                      PRIVATE ${FYAML_LINK_LIBRARIES} nlohmann_json::nlohmann_json)
# By path rather than an imported target, so that the installed package
# needs nothing more to find it.
target_include_directories(tenon_execution PRIVATE ${FYAML_INCLUDE_DIRS})
