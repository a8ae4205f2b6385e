# A nut to thread onto a bolt that stands on the bench, and a box 1.5 m up
# on the bolt's axis (issue 11 item 5). The box is far outside the corridor
# that the nut and the fingers pass (the nut's 8 mm along the axis, a finger
# of 50 mm, a margin of 10 mm): an obstacle for the path planner, not a
# blocker of the bolt's thread, so the task plans.
tenon: 1
units: mm
objects:
  bolt:
    shape: cylinder
    size: [40, 10, 10]
    pose: {position: [0, 0, 20], rotation: [0.7071068, 0, -0.7071068, 0]}
    fixed: true
    features:
      thread: {type: thread, internal: false, diameter: 10, width: 8, pitch: 1.5, center: [20, 0, 0], normal: l-axis}
  nut:
    shape: cylinder
    size: [16, 16, 8]
    pose: {position: [100, 0, 4]}
    features:
      thread: {type: thread, internal: true, diameter: 10, width: 8, pitch: 1.5, center: [0, 0, -4], normal: neg-h-axis}
  box:
    size: [100, 100, 100]
    pose: {position: [0, 0, 1540]}
    features:
      top: {type: rectangular-face, length: 100, width: 100, center: [0, 0, 50], normal: h-axis}
tasks:
  - thread nut with bolt
