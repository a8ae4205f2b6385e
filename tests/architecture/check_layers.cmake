# Keeps docs/architecture.md true: every dependency points down.
#
#   cmake -DSOURCE_DIR=... -DWORK=... -P check_layers.cmake
#
# 1. Configures the project in WORK with --graphviz and fails on any edge
#    from a room's target to a target of a higher room.
# 2. Fails when a public header (ROOM/include/tenon/...) includes a header of
#    a higher room, or a heavy third-party library that must stay private
#    (CGAL, Ceres, FCL, yaml-cpp, NLopt, OMPL).

# The rooms, lowest first; a target or header may use its own rank and below.
set(rank_tenon_core 0)
set(rank_tenon_kinematics 1)
set(rank_tenon_workspace 2)
set(rank_tenon_solver 2)
set(rank_tenon_geometry 3)
set(rank_tenon_planner 3)
set(rank_tenon_assembly 4)
set(rank_tenon_commands 5)
set(rank_tenon_motion 6)
set(rank_tenon_execution 7)
set(rank_tenon_pipeline 8)
set(rank_tenon 9)
set(rank_tenon_python 9)  # python/: the module tenon, beside the command
# Header folders (tenon/FOLDER/...) and the library they belong to.
set(folder_core tenon_core)
set(folder_kinematics tenon_kinematics)
set(folder_workspace tenon_workspace)
set(folder_solver tenon_solver)
set(folder_geometry tenon_geometry)
set(folder_planner tenon_planner)
set(folder_assembly tenon_assembly)
set(folder_commands tenon_commands)
set(folder_motion tenon_motion)
set(folder_execution tenon_execution)
set(folder_pipeline tenon_pipeline)

set(failures "")

# --- 1. the target graph -----------------------------------------------------
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(
  COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK}" -G Ninja -DTENON_BUILD_TESTS=OFF
          -DTENON_BUILD_BENCHMARKS=OFF "--graphviz=${WORK}/targets.dot"
  RESULT_VARIABLE configured OUTPUT_QUIET ERROR_VARIABLE configure_errors)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring for the target graph failed:\n${configure_errors}")
endif()
file(STRINGS "${WORK}/targets.dot" lines REGEX "//.* -> ")
set(edges 0)
foreach(line IN LISTS lines)
  if(line MATCHES "// ([A-Za-z0-9_:.-]+) -> ([A-Za-z0-9_:.-]+)")
    set(from "${CMAKE_MATCH_1}")
    set(to "${CMAKE_MATCH_2}")
    if(DEFINED rank_${from} AND DEFINED rank_${to})
      math(EXPR edges "${edges} + 1")
      if(rank_${to} GREATER rank_${from})
        string(APPEND failures "target ${from} (room ${rank_${from}}) links ${to} (room ${rank_${to}}), a higher room\n")
      endif()
    endif()
  endif()
endforeach()
if(edges LESS 8)
  string(APPEND failures "only ${edges} edges between Tenon's libraries in the graph: the parse is broken\n")
endif()

# --- 2. public headers -----------------------------------------------------------
file(GLOB_RECURSE headers RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/*/include/tenon/*.hpp")
set(checked 0)
foreach(header IN LISTS headers)
  if(NOT header MATCHES "^([a-z_]+)/include/tenon/([a-z_]+)/")
    continue()
  endif()
  set(folder "${CMAKE_MATCH_2}")
  if(NOT DEFINED folder_${folder})
    continue()
  endif()
  set(own_rank ${rank_${folder_${folder}}})
  math(EXPR checked "${checked} + 1")
  file(STRINGS "${SOURCE_DIR}/${header}" includes REGEX "^#include")
  foreach(include IN LISTS includes)
    if(include MATCHES "#include [<\"](CGAL|ceres|fcl|yaml-cpp|nlopt|ompl|glog|cholmod)")
      string(APPEND failures "${header} includes ${CMAKE_MATCH_1}, which must stay private to its library\n")
    elseif(include MATCHES "#include \"tenon/([a-z_]+)/" AND DEFINED folder_${CMAKE_MATCH_1})
      set(used "${CMAKE_MATCH_1}")
      if(rank_${folder_${used}} GREATER own_rank)
        string(APPEND failures "${header} (room ${own_rank}) includes tenon/${used}/ (room ${rank_${folder_${used}}})\n")
      endif()
    endif()
  endforeach()
endforeach()
if(checked LESS 20)
  string(APPEND failures "only ${checked} public headers found under ${SOURCE_DIR}: the scan is broken\n")
endif()

if(failures)
  message(FATAL_ERROR "upward dependencies:\n${failures}")
endif()
message(STATUS "${edges} library edges and ${checked} public headers point down")
