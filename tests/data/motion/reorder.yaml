# A spacer stands beside the peg, where the fingers must go to pick the peg
# up (issue 11: a scene where moving one task earlier clears the path).
# Task 2 puts the spacer into its holder; done first, it clears the way for
# task 1. The spacer is held across x, so the peg is not in its way.
tenon: 1
units: mm
objects:
  block:
    size: [80, 60, 40]
    fixed: true
    pose: {position: [450, 150, 20]}
    features:
      top: {type: rectangular-face, length: 80, width: 60, center: [0, 0, 20], normal: h-axis, inclusive: [bore]}
      bore: {type: cylindrical-hole, diameter: 10, depth: 20, center: [-20, 0, 20], normal: h-axis}
  peg:
    size: [20, 20, 20]
    pose: {position: [350, -200, 25]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 20, center: [0, 0, -30], normal: neg-h-axis}
      side-1: {type: rectangular-face, length: 20, width: 20, center: [0, 10, 0], normal: w-axis}
      side-2: {type: rectangular-face, length: 20, width: 20, center: [0, -10, 0], normal: neg-w-axis}
  spacer:
    size: [20, 20, 20]
    pose: {position: [350, -176, 25]}
    features:
      tip: {type: cylindrical-shaft, diameter: 7.8, height: 20, center: [0, 0, -30], normal: neg-h-axis}
      end-1: {type: rectangular-face, length: 20, width: 20, center: [10, 0, 0], normal: l-axis}
      end-2: {type: rectangular-face, length: 20, width: 20, center: [-10, 0, 0], normal: neg-l-axis}
  holder:
    size: [60, 60, 30]
    fixed: true
    pose: {position: [250, 300, 15]}
    features:
      socket: {type: cylindrical-hole, diameter: 8, depth: 15, center: [0, 0, 15], normal: h-axis}
tasks:
  - fit peg into block
  - fit spacer into holder
robot:
  arm: ur5e
  base: {position: [0, 0, 0], rotation: [1, 0, 0, 0]}
  gripper:
    opening: [0, 85]
    finger: [20, 8, 40]
    force: [5, 140]
    friction: 0.8
