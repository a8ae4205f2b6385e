# expect: robot.arm: unknown arm `kuka-kr6`
tenon: 1
objects:
  block:
    size: [4, 2, 1]
robot:
  arm: kuka-kr6
