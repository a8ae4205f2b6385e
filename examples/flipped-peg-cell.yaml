# A robot cell (docs/motion.md): a UR5e at the origin, a fixed block with a
# bore on the table before it, and a collared peg presented upside down, its
# shaft pointing up. The peg goes into the bore shaft first, a half turn
# from where it lies: a half turn about a horizontal axis reverses the
# vertical component of every approach, so no grasp holds the peg from
# above both where it lies and in the bore, and from the side the wrist
# meets the table. The robot puts the peg down on its side and grasps it
# again (a regrasp: docs/motion.md, "Regrasp"); `tenon plan --commands`
# lists the step's `move`, `release` and second `grasp`, and the paths of
# both transfers. Units mm; the robot keys as in the robot spec.
tenon: 1
units: mm
objects:
  block:
    size: [80, 60, 40]
    fixed: true
    pose: {position: [450, 150, 20]}
    features:
      top: {type: rectangular-face, length: 80, width: 60, center: [0, 0, 20], normal: h-axis, inclusive: [bore]}
      bore: {type: cylindrical-hole, diameter: 10, depth: 20, center: [0, 0, 20], normal: h-axis}
  peg:
    size: [30, 30, 30]
    pose: {position: [400, -200, 15], rotation: [0, 1, 0, 0]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 20, center: [0, 0, -35], normal: neg-h-axis}
      side-1: {type: rectangular-face, length: 30, width: 30, center: [0, 15, 0], normal: w-axis}
      side-2: {type: rectangular-face, length: 30, width: 30, center: [0, -15, 0], normal: neg-w-axis}
tasks:
  - fit peg into block
robot:
  arm: ur5e
  base: {position: [0, 0, 0], rotation: [1, 0, 0, 0]}
  gripper:
    opening: [0, 85]
    finger: [20, 8, 40]
    force: [5, 140]
    friction: 0.8
