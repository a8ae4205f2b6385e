#pragma once
// What the commands tests share: the plan of a workspace, a step's command
// by name, the refinement with or without the fingers' clearance, and the
// workspace of a peg whose collar ends inside a ring's well.

#include <gtest/gtest.h>

#include <string>

#include "tenon/commands/refine.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::commands {

/// The plan of `ws`, every question answered yes; expects it planned.
inline planner::PlanResult PlanIt(const Workspace& ws) {
  planner::FixedAnswerer yes(true);
  planner::PlanOptions po;
  po.answerer = &yes;
  planner::PlanResult plan = planner::Plan(ws, po);
  EXPECT_EQ(plan.status, planner::PlanStatus::kPlanned) << plan.explanation;
  return plan;
}

/// `plan` refined with the fingers' clearance on or off, the rest default.
inline Refinement RefineWith(const Workspace& ws, const planner::PlanResult& plan, bool finger_clearance) {
  Options o;
  o.finger_clearance = finger_clearance;
  return Refine(ws, plan, o);
}

/// The step's first command called `name`, or nullptr.
inline const Command* Find(const Step& s, const std::string& name) {
  for (const Command& c : s.commands)
    if (c.command == name) return &c;
  return nullptr;
}

/// `t` with its first `key` replaced by `value`.
inline std::string Replace(std::string t, const std::string& key, const std::string& value) {
  t.replace(t.find(key), key.size(), value);
  return t;
}

/// A peg whose shaft goes into a block's bore, through the well (diameter
/// WELL, to be replaced) of a ring standing on the block: the collar the
/// gripper holds ends up inside the well, so the fingers are in the ring's
/// cavity (a 50 well) or cut into its wall (a 14 well around the 12 collar
/// and fingers 2 thick).
inline constexpr const char* kWell = R"(tenon: 1
units: mm
objects:
  block:
    size: [100, 100, 20]
    fixed: true
    pose: {position: [0, 0, 10]}
    features:
      bore: {type: cylindrical-hole, diameter: 10, depth: 10, center: [0, 0, 10], normal: h-axis, chamfer: 1}
  ring:
    shape: cylinder
    size: [100, 100, 30]
    fixed: true
    pose: {position: [0, 0, 35]}
    features:
      well: {type: cylindrical-hole, diameter: WELL, depth: 30, center: [0, 0, 15], normal: h-axis}
  peg:
    shape: rod
    size: [12, 12, 10]
    pose: {position: [150, 0, 6], rotation: [0.7071067811865476, 0, 0.7071067811865476, 0]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.98, height: 15, center: [0, 0, 20], normal: h-axis}
      collar: {type: cylindrical-surface, diameter: 12, height: 10, center: [0, 0, 0], normal: h-axis}
robot:
  gripper: {opening: [0, 40], finger: [4, 2, 10], force: [5, 140]}
  accuracy: {position: 0.2, angle: 0.1}
tasks:
  - fit peg into block
)";

}  // namespace tenon::commands
