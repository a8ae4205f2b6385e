# Two pins, each all shaft and marked grasp: false, for a plate's two holes:
# no grasp can hold either pin, whichever hole it takes.
tenon: 1
units: mm
objects:
  plate:
    shape: rectangular-plate
    size: [100, 60, 10]
    fixed: true
    features:
      top: {type: rectangular-face, center: [0, 0, 5], normal: h-axis, length: 100, width: 60}
      h1: {type: cylindrical-hole, center: [-30, 0, 5], normal: h-axis, diameter: 8, depth: 10}
      h2: {type: cylindrical-hole, center: [30, 0, 5], normal: h-axis, diameter: 8, depth: 10}
  pin1:
    shape: cylinder
    size: [30, 7.9, 7.9]
    pose: {position: [-30, 80, 3.95], rotation: [0.7071068, 0, 0.7071068, 0]}
    features:
      end: {type: cylindrical-shaft, center: [15, 0, 0], normal: l-axis, diameter: 7.9, height: 30, grasp: false}
  pin2:
    shape: cylinder
    size: [30, 7.9, 7.9]
    pose: {position: [30, 80, 3.95], rotation: [0.7071068, 0, 0.7071068, 0]}
    features:
      end: {type: cylindrical-shaft, center: [15, 0, 0], normal: l-axis, diameter: 7.9, height: 30, grasp: false}
tasks:
  - fit pin1 into plate
  - fit pin2 into plate
