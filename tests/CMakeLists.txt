include(GoogleTest)
find_package(GTest REQUIRED)
add_subdirectory(workspace)
add_subdirectory(planner)
add_subdirectory(assembly)
add_subdirectory(commands)
add_subdirectory(geometry)
add_subdirectory(solver)
add_subdirectory(cli)
add_subdirectory(kinematics)
add_subdirectory(motion)
add_subdirectory(execution)
# docs/architecture.md's arrows: no target or public header uses a higher room.
add_test(NAME architecture_dependencies_point_down
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}/architecture-work
                 -P ${PROJECT_SOURCE_DIR}/tests/architecture/check_layers.cmake)
set_tests_properties(architecture_dependencies_point_down PROPERTIES TIMEOUT 300)
if(NOT TENON_SANITIZE)
  # The installed package works from another project (find_package(tenon)).
  add_test(NAME consumer_project_finds_installed_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK=${PROJECT_BINARY_DIR}/consumer-work -P ${PROJECT_SOURCE_DIR}/tests/consumer/run.cmake)
  set_tests_properties(consumer_project_finds_installed_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
add_subdirectory(docs)
