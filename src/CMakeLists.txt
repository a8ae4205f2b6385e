# The workspace model: objects, features, feature graph, classes, the task
# language, and reading workspace files.
tenon_add_library(tenon_workspace SOURCES
  lib/error.cpp lib/workspace.cpp lib/task_language.cpp lib/loader.cpp)
target_link_libraries(tenon_workspace PUBLIC tenon_kinematics PRIVATE yaml-cpp)
# yaml-cpp's inline node code trips g++ 12's dangling-pointer analysis.
set_source_files_properties(lib/loader.cpp PROPERTIES COMPILE_OPTIONS -Wno-dangling-pointer)
