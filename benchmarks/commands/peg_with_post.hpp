#pragma once
// The commands benchmarks' own workspace: a peg into a chamfered hole of a
// plate, a fixed post standing beside the hole, so that the fingers' clearance
// rules out some grasps (commands_bench.cpp, grasp_search.cpp, and the
// clearance tests, tests/commands/clearance_test.cpp). The peg's body is its
// collar and its tip shaft stands out of it, so that nothing but the shaft
// enters the hole.

#include <string>

namespace tenon::bench {

/// The workspace with the collar's `grasp:` key left as GRASP.
inline constexpr const char* kPegTemplate = R"(tenon: 1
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
      collar: {type: cylindrical-surface, diameter: 12, height: 10, center: [0, 0, 0], normal: h-axis, grasp: GRASP}
robot:
  accuracy: {position: 0.2, angle: 0.1}
tasks:
  - fit peg into plate
)";

/// The workspace with the collar's `grasp:` set to `grasp` ("true" or "false").
inline std::string PegWithPost(const std::string& grasp = "true") {
  std::string text = kPegTemplate;
  const std::string key = "GRASP";
  text.replace(text.find(key), key.size(), grasp);
  return text;
}

}  // namespace tenon::bench
