tenon_add_test(workspace_test SOURCES loader_test.cpp LIBS tenon_workspace)
tenon_add_test(bad_input_test SOURCES bad_input_test.cpp LIBS tenon_workspace)
