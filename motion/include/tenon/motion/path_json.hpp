#pragma once
// A step's path as the spec's keys of a step (`path`, `joints_at`, ...) and
// as text (docs/motion.md).

#include <string>

#include "tenon/motion/motion.hpp"

namespace tenon::motion {

/// A JSON object: with a path, `path` (joint waypoints in degrees, pick to
/// pre-insertion), `joints_at` {pick, pre_insert, final}, `held` (the moving
/// part's pose at each waypoint), `approach` and `approach_held` (the
/// straight segment to the final pose), `reach` (the grasps tried); without,
/// `path_failure` and `obstacles` (names).
std::string PathJson(const Workspace& workspace, const StepPath& path);

/// The same in a few lines of text.
std::string PathText(const Workspace& workspace, const StepPath& path);

}  // namespace tenon::motion
