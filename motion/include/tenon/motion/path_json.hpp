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
/// `path_failure` and `obstacles` (names). After a regrasp, `regrasp`
/// {placement, placements_tried, transfer: the same keys for the transfer
/// to the placement}.
std::string PathJson(const Workspace& workspace, const StepPath& path);

/// The commands a regrasp adds to its step after the step's `grasp`
/// (`grasp_command`, that command's JSON): `move` (to the placement on the
/// table), `release`, and `grasp` again there (the same command with the
/// gripper's pose of the second grasp, its contacts and mating axes moved
/// with the part). A JSON array, empty without a regrasp.
std::string RegraspCommandsJson(const Workspace& workspace, const StepPath& path, const std::string& grasp_command);

/// The same commands as lines of `tenon plan --commands`' text, to follow
/// the step's grasp line (`grasp_line`, without its newline): `move(OBJECT,
/// (x, y, z), rotation (w, x, y, z))` to the placement, `release(OBJECT)`,
/// and the grasp line again (the same contacts, opening and force) marked
/// "again where it was put down". Empty without a regrasp.
std::string RegraspCommandsText(const StepPath& path, const std::string& object, const std::string& grasp_line);

/// The same in a few lines of text.
std::string PathText(const Workspace& workspace, const StepPath& path);

}  // namespace tenon::motion
