# The Python module `tenon` (python/README.md): a compiled core, `tenon._tenon`
# (pybind11), under a pure-Python package. The package is assembled in
# ${CMAKE_BINARY_DIR}/python/tenon, so that PYTHONPATH=build/python imports
# it from the build tree; `cmake --install` puts it under
# ${TENON_PYTHON_INSTALL_DIR} (default lib/python3/dist-packages).
find_package(pybind11 CONFIG REQUIRED)

set(TENON_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/python/tenon")
pybind11_add_module(tenon_python MODULE src/module.cpp)
set_target_properties(tenon_python PROPERTIES
  OUTPUT_NAME _tenon
  LIBRARY_OUTPUT_DIRECTORY "${TENON_PYTHON_PACKAGE_DIR}")
target_link_libraries(tenon_python PRIVATE tenon_pipeline tenon_commands tenon_assembly tenon_planner tenon_solver
                      tenon_workspace tenon_warnings)

# The pure-Python files, copied next to the extension at build time.
set(python_sources __init__.py plots.py sweep.py)
set(copied "")
foreach(f IN LISTS python_sources)
  add_custom_command(OUTPUT "${TENON_PYTHON_PACKAGE_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/tenon/${f}" "${TENON_PYTHON_PACKAGE_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tenon/${f}")
  list(APPEND copied "${TENON_PYTHON_PACKAGE_DIR}/${f}")
endforeach()
add_custom_target(tenon_python_files ALL DEPENDS ${copied})
add_dependencies(tenon_python tenon_python_files)

set(TENON_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the tenon Python package (relative to the prefix)")
install(TARGETS tenon_python LIBRARY DESTINATION "${TENON_PYTHON_INSTALL_DIR}/tenon")
install(FILES ${copied} DESTINATION "${TENON_PYTHON_INSTALL_DIR}/tenon")

# The pytest suites (tests/python), run by ctest and so by scripts/test.sh:
# the bindings against the command, and the viewer in headless Chromium.
if(TENON_BUILD_TESTS)
  foreach(suite bindings viewer bench)
    add_test(NAME python_${suite}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python/test_${suite}.py
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${suite} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TENON_CLI=$<TARGET_FILE:tenon>"
      TIMEOUT 900)
  endforeach()
endif()
