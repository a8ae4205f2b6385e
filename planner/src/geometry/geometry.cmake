# The geometry component of the planner (accessibility of features on a solid
# model of the subassembly). Included by planner/CMakeLists.txt. CGAL is kept
# to collision_model.cpp and mesh_io.cpp, FCL to fcl_cross_check.cpp; neither
# appears in a public header.
add_library(tenon_geometry STATIC
  ${CMAKE_CURRENT_LIST_DIR}/feature_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/part_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep.cpp
  ${CMAKE_CURRENT_LIST_DIR}/subassembly.cpp
  ${CMAKE_CURRENT_LIST_DIR}/collision_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_io.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fcl_cross_check.cpp)
add_library(tenon::tenon_geometry ALIAS tenon_geometry)
target_include_directories(tenon_geometry
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/../../include>
  PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(tenon_geometry
  PUBLIC tenon_kinematics tenon_workspace
  PRIVATE CGAL::CGAL fcl $<BUILD_INTERFACE:tenon_warnings>)
# Exported with the other tenon targets, since the planner library that links
# it is; the headers are installed with planner/include by the planner.
install(TARGETS tenon_geometry EXPORT tenonTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
