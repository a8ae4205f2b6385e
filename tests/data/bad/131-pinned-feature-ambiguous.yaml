# expect: task 1 "fit peg.END into block.hole": `END` matches several features of peg
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      hole: {type: cylindrical-hole, diameter: 0.5, depth: 0.5, center: [0, 0, 0.5], normal: h-axis}
  peg:
    size: [2, 0.5, 0.5]
    pose: {position: [0, 5, 0]}
    features:
      end: {type: cylindrical-shaft, diameter: 0.5, height: 2, center: [-1, 0, 0], normal: neg-l-axis}
      End: {type: cylindrical-shaft, diameter: 0.5, height: 2, center: [1, 0, 0], normal: l-axis}
tasks:
  - fit peg.END into block.hole
