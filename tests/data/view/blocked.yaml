# A peg resting across the mouth of the hole another peg needs: at the
# bench, block.h2 is blocked by peg-1, which must go into block.h1 first
# (the viewer draws h2 red at step 0; tests/python/test_viewer.py).
tenon: 1
units: mm
objects:
  block:
    size: [60, 30, 20]
    fixed: true
    pose: {position: [0, 0, 10]}
    features:
      h1: {type: cylindrical-hole, diameter: 10, depth: 15, center: [-15, 0, 10], normal: h-axis}
      h2: {type: cylindrical-hole, diameter: 6, depth: 15, center: [15, 0, 10], normal: h-axis}
  peg-1:
    size: [20, 9.8, 9.8]
    shape: cylinder
    pose: {position: [15, 0, 30]}
    features:
      s1: {type: cylindrical-shaft, diameter: 9.8, height: 20, center: [-10, 0, 0], normal: neg-l-axis}
  peg-2:
    size: [20, 5.8, 5.8]
    shape: cylinder
    pose: {position: [60, 40, 10]}
    features:
      s2: {type: cylindrical-shaft, diameter: 5.8, height: 20, center: [-10, 0, 0], normal: neg-l-axis}
tasks:
  - fit peg-1 into block
  - fit peg-2 into block
