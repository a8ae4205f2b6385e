# The solid model of parts and subassemblies (accessibility of features),
# behind a plain interface: CGAL is kept to collision_model.cpp and
# mesh_io.cpp and appears in no header.
tenon_add_library(tenon_geometry SOURCES
  src/feature_geometry.cpp src/part_geometry.cpp src/sweep.cpp src/subassembly.cpp
  src/collision_model.cpp src/mesh_io.cpp src/interference.cpp src/box_material.cpp)
target_include_directories(tenon_geometry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tenon_geometry PUBLIC tenon_workspace tenon_kinematics PRIVATE CGAL::CGAL)

# An independent accessibility test with FCL, to cross-check the CGAL one in
# the tests and the benchmarks; not part of the installed package.
if(TENON_BUILD_TESTS OR TENON_BUILD_BENCHMARKS)
  find_package(fcl 0.7 REQUIRED)
  add_library(tenon_geometry_fcl STATIC fcl/fcl_cross_check.cpp)
  target_include_directories(tenon_geometry_fcl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fcl/include)
  target_link_libraries(tenon_geometry_fcl PUBLIC tenon_geometry PRIVATE fcl tenon_warnings)
endif()
