# The bottom room: the error types every library raises, and text helpers.
tenon_add_library(tenon_core SOURCES src/error.cpp src/text.cpp)
