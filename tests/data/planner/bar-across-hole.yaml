# A bar lies across the plate's closer-fitting hole h1: the rules choose h1,
# the geometric model rejects that plan, and the planner takes h2. The trace
# must show the new choice after the rejection (issue 14 item 12).
tenon: 1
objects:
  plate:
    size: [10, 6, 1]
    fixed: true
    features:
      h1: {type: cylindrical-hole, diameter: 1.0, depth: 1, center: [-2, 0, 0.5]}
      h2: {type: cylindrical-hole, diameter: 1.2, depth: 1, center: [2, 0, 0.5]}
  peg:
    size: [2, 1, 1]
    pose: {position: [0, 10, 1]}
    features:
      s: {type: cylindrical-shaft, diameter: 1.0, height: 2, center: [0, 0, -0.5], normal: neg-h-axis}
  bar:
    size: [3, 1, 1]
    pose: {position: [-2, 0, 1.0]}
    features:
      end: {type: rectangular-face, length: 1, width: 1, center: [0.5, 0, 0], normal: l-axis}
tasks:
  - fit peg into plate
