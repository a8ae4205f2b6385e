# A bolt screwed into a tapped block by a UR5e (issue 11: a thread's path).
# The bolt waits upright above the table, its shank down; the shank stands
# 12 out of the bolt's box, as long as the tapped hole's thread. Units mm.
tenon: 1
units: mm
objects:
  block:
    size: [60, 40, 30]
    fixed: true
    pose: {position: [0, 0, 15]}
    features:
      tap: {type: thread, internal: true, diameter: 8, pitch: 1.25, width: 12, center: [0, 0, 15], normal: h-axis, chamfer: 0.5}
  bolt:
    size: [40, 13, 13]
    mass: 0.02
    pose: {position: [150, 0, 33], rotation: [0.7071067811865476, 0, -0.7071067811865476, 0]}
    features:
      shank: {type: thread, internal: false, diameter: 8, pitch: 1.25, width: 12, center: [-32, 0, 0], normal: neg-l-axis, chamfer: 0.5}
      head: {type: cylindrical-surface, diameter: 13, height: 15, center: [12, 0, 0], normal: l-axis}
robot:
  arm: ur5e
  base: {position: [0, -400, 0]}
  gripper: {opening: [0, 85], finger: [20, 8, 40], force: [5, 140], friction: 0.8}
  accuracy: {position: 0.2, angle: 0.5}
tasks:
  - thread block with bolt
