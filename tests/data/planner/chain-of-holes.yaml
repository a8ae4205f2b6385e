# Seven pegs for twelve holes in a row, each hole adjacent to the next: with
# every accessibility question answered "no", no two pegs may take adjacent
# holes, and at most six fit (planner_counts_test).
tenon: 1
units: mm
objects:
  plate:
    size: [140, 20, 10]
    fixed: true
    pose: {position: [0, 0, 5]}
    features:
      h1: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [-50, 0, 5], normal: h-axis, adjacent: [h2]}
      h2: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [-40, 0, 5], normal: h-axis, adjacent: [h1, h3]}
      h3: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [-30, 0, 5], normal: h-axis, adjacent: [h2, h4]}
      h4: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [-20, 0, 5], normal: h-axis, adjacent: [h3, h5]}
      h5: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [-10, 0, 5], normal: h-axis, adjacent: [h4, h6]}
      h6: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [0, 0, 5], normal: h-axis, adjacent: [h5, h7]}
      h7: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [10, 0, 5], normal: h-axis, adjacent: [h6, h8]}
      h8: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [20, 0, 5], normal: h-axis, adjacent: [h7, h9]}
      h9: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [30, 0, 5], normal: h-axis, adjacent: [h8, h10]}
      h10: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [40, 0, 5], normal: h-axis, adjacent: [h9, h11]}
      h11: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [50, 0, 5], normal: h-axis, adjacent: [h10, h12]}
      h12: {type: cylindrical-hole, diameter: 8.2, depth: 8, center: [60, 0, 5], normal: h-axis, adjacent: [h11]}
  peg-1:
    size: [14, 14, 8]
    pose: {position: [20, -65, 4]}
    features:
      s1: {type: cylindrical-shaft, diameter: 7.8, height: 8, center: [0, 0, -4], normal: neg-h-axis}
  peg-2:
    size: [14, 14, 8]
    pose: {position: [40, -65, 4]}
    features:
      s1: {type: cylindrical-shaft, diameter: 7.8, height: 8, center: [0, 0, -4], normal: neg-h-axis}
  peg-3:
    size: [14, 14, 8]
    pose: {position: [60, -65, 4]}
    features:
      s1: {type: cylindrical-shaft, diameter: 7.8, height: 8, center: [0, 0, -4], normal: neg-h-axis}
  peg-4:
    size: [14, 14, 8]
    pose: {position: [80, -65, 4]}
    features:
      s1: {type: cylindrical-shaft, diameter: 7.8, height: 8, center: [0, 0, -4], normal: neg-h-axis}
  peg-5:
    size: [14, 14, 8]
    pose: {position: [100, -65, 4]}
    features:
      s1: {type: cylindrical-shaft, diameter: 7.8, height: 8, center: [0, 0, -4], normal: neg-h-axis}
  peg-6:
    size: [14, 14, 8]
    pose: {position: [120, -65, 4]}
    features:
      s1: {type: cylindrical-shaft, diameter: 7.8, height: 8, center: [0, 0, -4], normal: neg-h-axis}
  peg-7:
    size: [14, 14, 8]
    pose: {position: [140, -65, 4]}
    features:
      s1: {type: cylindrical-shaft, diameter: 7.8, height: 8, center: [0, 0, -4], normal: neg-h-axis}
tasks:
  - fit peg-1 into plate
  - fit peg-2 into plate
  - fit peg-3 into plate
  - fit peg-4 into plate
  - fit peg-5 into plate
  - fit peg-6 into plate
  - fit peg-7 into plate
