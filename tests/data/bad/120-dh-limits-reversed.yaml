# expect: robot.arm.dh[0].limits: the range is empty, min 90 > max -90
tenon: 1
objects:
  block:
    size: [4, 2, 1]
robot:
  arm:
    dh:
      - {a: 0, alpha: 90, d: 162.5, offset: 0, limits: [90, -90]}
