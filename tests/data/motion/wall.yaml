# A wall between the parts and the assembly: no arm pose reaches the block
# past it, and the plan is infeasible with the wall named (issue 11).
tenon: 1
units: mm
objects:
  block:
    size: [80, 60, 40]
    fixed: true
    pose: {position: [400, 350, 20]}
    features:
      top: {type: rectangular-face, length: 80, width: 60, center: [0, 0, 20], normal: h-axis, inclusive: [bore-1, bore-2]}
      bore-1: {type: cylindrical-hole, diameter: 10, depth: 20, center: [-20, 0, 20], normal: h-axis}
      bore-2: {type: cylindrical-hole, diameter: 10, depth: 20, center: [20, 0, 20], normal: h-axis}
  peg-a:
    size: [20, 20, 20]
    pose: {position: [350, -200, 25]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 20, center: [0, 0, -30], normal: neg-h-axis}
      side-1: {type: rectangular-face, length: 20, width: 20, center: [0, 10, 0], normal: w-axis}
      side-2: {type: rectangular-face, length: 20, width: 20, center: [0, -10, 0], normal: neg-w-axis}
  peg-b:
    size: [20, 20, 20]
    pose: {position: [450, -200, 25]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 20, center: [0, 0, -30], normal: neg-h-axis}
      side-1: {type: rectangular-face, length: 20, width: 20, center: [0, 10, 0], normal: w-axis}
      side-2: {type: rectangular-face, length: 20, width: 20, center: [0, -10, 0], normal: neg-w-axis}
  wall:
    size: [3000, 1500, 20]
    fixed: true
    pose: {position: [0, 100, 750], rotation: [0.7071068, 0.7071068, 0, 0]}
    features:
      face: {type: rectangular-face, length: 3000, width: 1500, center: [0, 0, 10], normal: h-axis}
tasks:
  - fit peg-a into block
robot:
  arm: ur5e
  base: {position: [0, 0, 0], rotation: [1, 0, 0, 0]}
  gripper:
    opening: [0, 85]
    finger: [20, 8, 40]
    force: [5, 140]
    friction: 0.8
