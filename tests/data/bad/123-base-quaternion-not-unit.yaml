# expect: robot.base.rotation: not a unit quaternion
tenon: 1
objects:
  block:
    size: [4, 2, 1]
robot:
  arm: puma560
  base: {position: [0, -400, 0], rotation: [1, 1, 0, 0]}
