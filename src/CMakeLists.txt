# The `tenon` command: argument parsing and printing; nothing links it.
add_executable(tenon main.cpp input.cpp warnings.cpp validate.cpp plan.cpp solve.cpp access.cpp path.cpp execute.cpp)
# view and export (docs/cli.md): the page's assets (three.js from
# build/viewer/node_modules, installed by scripts/setup.sh with npm ci from
# viewer/package-lock.json; viewer/viewer.js; viewer/page.html) compiled in.
set(TENON_THREE_JS "${CMAKE_BINARY_DIR}/viewer/node_modules/three/build/three.min.js" CACHE FILEPATH
    "three.min.js inlined into the pages of `tenon view`")
set(viewer_assets "${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp")
set(viewer_inputs "${PROJECT_SOURCE_DIR}/viewer/viewer.js" "${PROJECT_SOURCE_DIR}/viewer/page.html"
    "${PROJECT_SOURCE_DIR}/viewer/embed.cmake")
if(EXISTS "${TENON_THREE_JS}")
  list(APPEND viewer_inputs "${TENON_THREE_JS}")
else()
  message(STATUS "tenon view: no ${TENON_THREE_JS} (scripts/setup.sh installs it): the command will say so")
endif()
add_custom_command(OUTPUT "${viewer_assets}"
  COMMAND ${CMAKE_COMMAND} -DTHREE=${TENON_THREE_JS} -DSCRIPT=${PROJECT_SOURCE_DIR}/viewer/viewer.js
          -DPAGE=${PROJECT_SOURCE_DIR}/viewer/page.html -DOUT=${viewer_assets} -P ${PROJECT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS ${viewer_inputs} COMMENT "Embedding the viewer's assets")
target_sources(tenon PRIVATE scene.cpp view.cpp export.cpp generate.cpp bench.cpp "${viewer_assets}")
# bench: the suite file (yaml-cpp), and the Python that draws its plots
# (python/tenon/plots.py, from the build tree).
find_package(yaml-cpp REQUIRED)
target_link_libraries(tenon PRIVATE yaml-cpp)
if(NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
# Installed, the command finds the package at PREFIX/TENON_PYTHON_INSTALL_DIR
# from its own PREFIX/bin (the cache entry python/CMakeLists.txt documents).
set(TENON_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the tenon Python package (relative to the prefix)")
target_compile_definitions(tenon PRIVATE TENON_PYTHON="${Python3_EXECUTABLE}"
                           TENON_PYTHON_DIR="${CMAKE_BINARY_DIR}/python"
                           TENON_PYTHON_INSTALL_DIR="${TENON_PYTHON_INSTALL_DIR}")
target_link_libraries(tenon PRIVATE tenon_pipeline tenon_execution tenon_motion tenon_commands tenon_assembly tenon_planner tenon_solver tenon_workspace
                      nlohmann_json::nlohmann_json CLI11::CLI11 glog::glog tenon_warnings)
target_compile_definitions(tenon PRIVATE TENON_VERSION="${PROJECT_VERSION}")
install(TARGETS tenon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
