# expect: robot.arm.dh[1].d: must be a finite number
tenon: 1
objects:
  block:
    size: [4, 2, 1]
robot:
  arm:
    dh:
      - {a: 0, alpha: 90, d: 162.5, offset: 0, limits: [-360, 360]}
      - {a: -425, alpha: 0, d: .nan, offset: 0}
