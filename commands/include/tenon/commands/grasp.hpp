#pragma once
// The grasp of a moving part by a parallel-jaw gripper: a simple, explicit
// rule (no optimiser yet; docs/commands.md).

#include <string>
#include <vector>

#include "tenon/commands/step.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::commands {

/// The gripper `robot` describes, or, without `gripper`, a default sized to
/// the parts: opening [0, 1.25 x the largest extent of any object], fingers
/// 0.3, 0.1 and 0.5 of it, force [5, 140] N, pad friction 0.8.
Robot::Gripper EffectiveGripper(const Workspace& workspace);

/// Chooses how to hold `object` (index into workspace.objects) at its pose
/// `world_T_object`. Candidates: a cylindrical surface or shaft (the jaws
/// across its diameter) and each pair of opposite faces (normals opposed,
/// the jaws the faces' distance apart); never a feature in `excluded`
/// (this step's mating features and those used by earlier steps), a hidden
/// one, or one marked `grasp: false`. A candidate is rejected, with its
/// reason, when its opening is outside the gripper's range. The widest
/// admissible candidate wins (the largest moment arm against a turn about
/// the closing axis); with none, the jaws close across the body's smallest
/// extent if it fits (`part.body`). The grip force holds the weight `mass`
/// (kg) by friction with `safety`; `ok` is false when nothing fits or the
/// force exceeds the range, with the reason in `why`.
Grasp ChooseGrasp(const Workspace& workspace, int object, const kinematics::Pose& world_T_object,
                  const std::vector<int>& excluded, double mass, double safety, bool& ok);

}  // namespace tenon::commands
