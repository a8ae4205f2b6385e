# expect: robot.gripper.opening: the range is empty, min 90 > max 85
tenon: 1
objects:
  block:
    size: [4, 2, 1]
robot:
  gripper:
    opening: [90, 85]
