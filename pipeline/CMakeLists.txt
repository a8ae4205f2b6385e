# The planning pipeline (docs/architecture.md): the strategic planner with
# every engine that answers or checks it (the solid model, the commands'
# feasibility, the robot's reach and paths), and the refinement to commands.
# The one place that wires them, for the command and the Python module.
tenon_add_library(tenon_pipeline SOURCES src/pipeline.cpp)
target_link_libraries(tenon_pipeline PUBLIC tenon_motion tenon_commands tenon_assembly tenon_planner tenon_workspace)
