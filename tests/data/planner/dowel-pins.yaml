# Two dowel pins, each all shaft (30 long), for a plate's two chamfered
# holes 10 deep: each pin is held on the 20 of its shaft that stays out.
tenon: 1
units: mm
objects:
  plate:
    shape: rectangular-plate
    size: [100, 60, 10]
    fixed: true
    features:
      top: {type: rectangular-face, center: [0, 0, 5], normal: h-axis, length: 100, width: 60}
      h1: {type: cylindrical-hole, center: [-30, 0, 5], normal: h-axis, diameter: 8, depth: 10, chamfer: 0.5}
      h2: {type: cylindrical-hole, center: [30, 0, 5], normal: h-axis, diameter: 8, depth: 10, chamfer: 0.5}
  pin1:
    shape: cylinder
    size: [30, 7.9, 7.9]
    pose: {position: [-30, 80, 3.95]}
    features:
      end: {type: cylindrical-shaft, center: [15, 0, 0], normal: l-axis, diameter: 7.9, height: 30}
  pin2:
    shape: cylinder
    size: [30, 7.9, 7.9]
    pose: {position: [30, 80, 3.95]}
    features:
      end: {type: cylindrical-shaft, center: [15, 0, 0], normal: l-axis, diameter: 7.9, height: 30}
tasks:
  - fit pin1 into plate
  - fit pin2 into plate
