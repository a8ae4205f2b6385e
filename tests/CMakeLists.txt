include(GoogleTest)
find_package(GTest REQUIRED)
add_subdirectory(src)
add_subdirectory(planner)
