#pragma once
// The gripper of a workspace: its `robot.gripper`, or the default sized to
// the parts (robot-and-commands.md: "without gripper, a default one sized to
// the parts"). The one definition, read by the solid model's approach
// corridor (the fingers' length), the grasp and the robot's hand.

#include "tenon/workspace/workspace.hpp"

namespace tenon {

/// `robot.gripper` when the file has it; otherwise opening [0, 1.25 x L],
/// fingers 0.15 L wide, 0.05 L thick and 0.5 L long, force [5, 140] N, pad
/// friction 0.8, with L the largest extent of any object (100 when none
/// has a size).
Robot::Gripper WorkspaceGripper(const Workspace& workspace);

}  // namespace tenon
