# The workspace model (objects, features, feature graph, tasks, relations,
# operations) and reading workspace files; yaml-cpp stays private. Each
# operation is one file in src/operations/.
tenon_add_library(tenon_workspace SOURCES
  src/workspace.cpp src/task_language.cpp src/loader.cpp src/check.cpp src/operation.cpp
  src/operations/insertion.cpp src/operations/fit.cpp src/operations/thread.cpp src/operations/double_insert.cpp)
target_link_libraries(tenon_workspace PUBLIC tenon_kinematics tenon_core PRIVATE yaml-cpp)
# yaml-cpp's inline node code trips g++ 12's dangling-pointer analysis.
set_source_files_properties(src/loader.cpp PROPERTIES COMPILE_OPTIONS -Wno-dangling-pointer)
