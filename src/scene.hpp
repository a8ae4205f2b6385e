#pragma once
// The plan of a workspace as a scene: each part's solids in its own frame,
// and where every part is after each step (for `tenon view` and
// `tenon export`, docs/cli.md).

#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "tenon/assembly/geometric_model.hpp"
#include "tenon/geometry/triangle_mesh.hpp"
#include "tenon/planner/planner.hpp"

namespace tenon::cli {

struct PlanScene {
  /// Per object: its solids (part frame), as the geometric model builds them.
  std::vector<std::vector<geometry::TriangleMesh>> solids;
  /// Per object: the box of its solids (part frame).
  std::vector<Eigen::AlignedBox3d> boxes;
  planner::PlanResult plan;
  /// states[k]: after k steps of the plan (states[0] the bench); only
  /// states[0] when the plan is not planned.
  std::vector<assembly::AssemblyState> states;
};

/// Plans `ws` with the command's options on the solid model and executes
/// every step. Throws InvalidInput for a part whose solid cannot be built.
PlanScene BuildScene(const Workspace& ws, const assembly::GeometricModel& model, const Options& options);

/// Writes `bytes` to `path` whole or not at all (a temporary file in the
/// same folder, renamed). Throws InvalidInput naming the path and why.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace tenon::cli
