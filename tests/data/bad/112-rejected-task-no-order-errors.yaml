# expect: no object named `pin`
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      hole: {type: cylindrical-hole, diameter: 0.5, depth: 0.5, center: [0, 0, 0.5], normal: h-axis}
  peg:
    size: [2, 0.5, 0.5]
    features:
      end: {type: cylindrical-shaft, diameter: 0.5, height: 2, center: [-1, 0, 0], normal: neg-l-axis}
tasks:
  - fit pin into block
  - fit peg into block
order:
  - 1 precedes 2
