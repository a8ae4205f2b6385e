# The cell with a pillar between the pegs and the block: the arm must go
# round it (issue 11: a path found by the search, and, within too small a
# budget, the pillar named as what blocks it). The pegs' tips stand 10 out
# of their boxes into bores 10 deep, so that the boxes rest on the block's
# top where the fingers hold them (docs/commands.md).
tenon: 1
units: mm
objects:
  block:
    size: [80, 60, 40]
    fixed: true
    pose: {position: [450, 150, 20]}
    features:
      top: {type: rectangular-face, length: 80, width: 60, center: [0, 0, 20], normal: h-axis, inclusive: [bore-1, bore-2]}
      bore-1: {type: cylindrical-hole, diameter: 10, depth: 10, center: [-20, 0, 20], normal: h-axis}
      bore-2: {type: cylindrical-hole, diameter: 10, depth: 10, center: [20, 0, 20], normal: h-axis}
  peg-a:
    size: [20, 20, 20]
    pose: {position: [350, -200, 25]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 10, center: [0, 0, -20], normal: neg-h-axis}
      side-1: {type: rectangular-face, length: 20, width: 20, center: [0, 10, 0], normal: w-axis}
      side-2: {type: rectangular-face, length: 20, width: 20, center: [0, -10, 0], normal: neg-w-axis}
  peg-b:
    size: [20, 20, 20]
    pose: {position: [450, -200, 25]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 10, center: [0, 0, -20], normal: neg-h-axis}
      side-1: {type: rectangular-face, length: 20, width: 20, center: [0, 10, 0], normal: w-axis}
      side-2: {type: rectangular-face, length: 20, width: 20, center: [0, -10, 0], normal: neg-w-axis}
  pillar:
    size: [600, 60, 60]
    fixed: true
    pose: {position: [470, -40, 300], rotation: [0.7071068, 0, 0.7071068, 0]}
    features:
      top: {type: rectangular-face, length: 60, width: 60, center: [300, 0, 0], normal: l-axis}
tasks:
  - fit peg-a into block
  - fit peg-b into block
robot:
  arm: ur5e
  base: {position: [0, 0, 0], rotation: [1, 0, 0, 0]}
  gripper:
    opening: [0, 85]
    finger: [20, 8, 40]
    force: [5, 140]
    friction: 0.8
