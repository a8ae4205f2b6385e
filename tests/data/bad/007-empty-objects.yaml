# expect: the workspace has no objects
tenon: 1
objects: {}
