# docs/schema/ checked against what Tenon reads and prints (check_schemas.py,
# Debian's python3 with python3-jsonschema and python3-yaml: scripts/setup.sh).
set(TENON_DOCS_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with jsonschema and yaml, for the docs tests")
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_schemas.py --source ${PROJECT_SOURCE_DIR})
add_test(NAME docs_workspace_schema_accepts_what_tenon_accepts
         COMMAND ${TENON_DOCS_PYTHON} ${_check} --tenon $<TARGET_FILE:tenon> workspaces)
add_test(NAME docs_output_schemas_match_outputs
         COMMAND ${TENON_DOCS_PYTHON} ${_check} --tenon $<TARGET_FILE:tenon> outputs)
if(NOT TENON_SANITIZE)
  # About the schemas and the tree, not the code: once, in the plain build.
  add_test(NAME docs_schemas_reject_renamed_fields
           COMMAND ${TENON_DOCS_PYTHON} ${_check} --tenon $<TARGET_FILE:tenon> renames)
  set_tests_properties(docs_schemas_reject_renamed_fields PROPERTIES TIMEOUT 600)
  add_test(NAME docs_tree_refers_to_nothing_outside_it
           COMMAND ${TENON_DOCS_PYTHON} ${_check} self-contained)
endif()
set_tests_properties(docs_workspace_schema_accepts_what_tenon_accepts docs_output_schemas_match_outputs
                     PROPERTIES TIMEOUT 600)
