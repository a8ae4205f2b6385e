include(GoogleTest)
find_package(GTest REQUIRED)
add_subdirectory(src)
