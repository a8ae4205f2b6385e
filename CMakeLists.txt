cmake_minimum_required(VERSION 3.25)
project(tenon VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Task-level robot planner for assembly operations")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TENON_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TENON_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(TENON_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(TENON_BUILD_PYTHON "Build the Python module tenon (python/, pybind11)" ON)
set(TENON_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(TENON_BUILD_FUZZERS)
  # Every library a fuzz target links is instrumented for coverage.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TENON_SANITIZE OR TENON_BUILD_FUZZERS)
  # Under AddressSanitizer Eigen stops trusting malloc's alignment and
  # switches to its own aligned allocator, while Debian's Ceres, built
  # without the sanitizer, uses malloc: a matrix allocated on one side and
  # freed on the other is then reported as a heap-buffer-overflow. Keep
  # every translation unit on the system libraries' allocator (glibc's
  # malloc is 16-byte aligned on x86-64).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(TENON_SANITIZE)
  add_compile_options(-fsanitize=${TENON_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TENON_SANITIZE})
endif()

option(TENON_COMPRESS_DEBUG_INFO "Compress the debug information of objects and programs (-gz)" ON)
if(TENON_COMPRESS_DEBUG_INFO)
  # Every program that links the geometry library carries the debug
  # information of CGAL's and Ceres' templates: 180 to 270 MB a program,
  # 7 GB for a build tree with the tests. zlib brings that to about a third;
  # gdb, addr2line and the sanitizers' symbolizers read it as it is.
  include(CheckCXXCompilerFlag)
  include(CheckLinkerFlag)
  check_cxx_compiler_flag(-gz TENON_CXX_HAS_GZ)
  check_linker_flag(CXX -gz TENON_LINKER_HAS_GZ)
  if(TENON_CXX_HAS_GZ AND TENON_LINKER_HAS_GZ)
    add_compile_options(-gz)
    add_link_options(-gz)
  endif()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/TenonLibrary.cmake)

# Every dependency is a Debian 12 package found on the system; nothing is
# downloaded while configuring.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# The workspace reader: libfyaml for YAML, simdjson for a JSON file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FYAML REQUIRED libfyaml)
find_package(simdjson REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)

add_library(tenon_warnings INTERFACE)
target_compile_options(tenon_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)

# The rooms, lowest first (docs/architecture.md): every dependency points to
# a room listed before it.
add_subdirectory(core)
add_subdirectory(kinematics)
add_subdirectory(workspace)
add_subdirectory(solver)
add_subdirectory(geometry)
add_subdirectory(planner)
add_subdirectory(assembly)
add_subdirectory(commands)
add_subdirectory(motion)
add_subdirectory(execution)
add_subdirectory(pipeline)
add_subdirectory(src)

if(TENON_BUILD_TESTS OR TENON_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)  # the random-instance generators live there
endif()
if(TENON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TENON_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
# The Python module (python/README.md); not in sanitizer or fuzzing builds,
# whose runtime an unsanitized interpreter cannot load.
if(TENON_BUILD_PYTHON AND NOT TENON_SANITIZE AND NOT TENON_BUILD_FUZZERS)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  # pybind11 finds it with FindPython, whose hint is Python_EXECUTABLE.
  set(Python_EXECUTABLE "${Python3_EXECUTABLE}")
  set(PYBIND11_FINDPYTHON ON)
  add_subdirectory(python)
endif()

install(EXPORT tenonTargets NAMESPACE tenon:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tenon)
configure_package_config_file(cmake/tenonConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tenonConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tenon)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tenonConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tenonConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tenonConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tenon)
