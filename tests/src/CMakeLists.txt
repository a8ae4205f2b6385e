tenon_add_test(workspace_test SOURCES loader_test.cpp LIBS tenon_workspace)
