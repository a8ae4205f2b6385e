# The nut and the bolt of far-box-on-bolt-axis.yaml, and a bar lying across
# the bolt's axis 30 mm above its end: inside the corridor that the nut and
# the fingers pass, so the bolt's thread is blocked and the task infeasible.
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
  bar:
    size: [100, 10, 10]
    pose: {position: [0, 0, 75]}
    features:
      end: {type: rectangular-face, length: 10, width: 10, center: [50, 0, 0], normal: l-axis}
tasks:
  - thread nut with bolt
