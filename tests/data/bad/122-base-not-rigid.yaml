# expect: robot.base.matrix: not a rigid transform
tenon: 1
objects:
  block:
    size: [4, 2, 1]
robot:
  arm: ur5e
  base:
    matrix: [[2, 0, 0, 0], [0, 1, 0, -400], [0, 0, 1, 0], [0, 0, 0, 1]]
