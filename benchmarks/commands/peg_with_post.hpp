#pragma once
// The commands benchmarks' own workspace: a peg into a chamfered hole of a
// plate, a fixed post standing beside the hole, so that the fingers' clearance
// rules out some grasps (commands_bench.cpp, grasp_search.cpp).

namespace tenon::bench {

inline constexpr const char* kPeg = R"(tenon: 1
units: mm
objects:
  plate:
    size: [50, 50, 10]
    fixed: true
    pose: {position: [0, 0, 5]}
    features:
      hole: {type: cylindrical-hole, diameter: 10, depth: 10, center: [0, 0, 5], normal: h-axis, chamfer: 1}
  post:
    size: [30, 8, 8]
    fixed: true
    pose: {position: [14, 0, 25], rotation: [0.7071067811865476, 0, 0.7071067811865476, 0]}
  peg:
    shape: rod
    size: [12, 12, 10]
    pose: {position: [80, 0, 6], rotation: [0.7071067811865476, 0, 0.7071067811865476, 0]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.98, height: 15, center: [0, 0, 20], normal: h-axis}
      collar: {type: cylindrical-surface, diameter: 12, height: 10, center: [0, 0, 0], normal: h-axis}
robot:
  accuracy: {position: 0.2, angle: 0.1}
tasks:
  - fit peg into plate
)";

}  // namespace tenon::bench
