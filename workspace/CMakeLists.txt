# The workspace model (objects, features, feature graph, tasks, relations,
# operations) and reading workspace files (the jobs of reading in
# src/loader_internal.hpp); libfyaml and simdjson stay private. Each
# operation is one file in src/operations/.
tenon_add_library(tenon_workspace SOURCES
  src/workspace.cpp src/task_language.cpp src/check.cpp src/operation.cpp
  src/document.cpp src/document_yaml.cpp src/document_json.cpp
  src/loader.cpp src/loader_values.cpp src/loader_model.cpp src/loader_graph.cpp src/loader_sizes.cpp
  src/loader_checks.cpp src/loader_robot.cpp src/keying.cpp src/gripper.cpp src/units.cpp
  src/operations/insertion.cpp src/operations/fit.cpp src/operations/thread.cpp src/operations/double_insert.cpp)
target_link_libraries(tenon_workspace PUBLIC tenon_kinematics tenon_core PRIVATE ${FYAML_LINK_LIBRARIES} simdjson::simdjson)
target_include_directories(tenon_workspace PRIVATE ${FYAML_INCLUDE_DIRS})
