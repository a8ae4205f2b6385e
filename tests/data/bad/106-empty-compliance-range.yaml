# expect: robot.compliance.lateral: the range is empty, min 0.5 > max 0.1
tenon: 1
objects:
  block:
    size: [4, 2, 1]
robot:
  compliance:
    lateral: [0.5, 0.1]
