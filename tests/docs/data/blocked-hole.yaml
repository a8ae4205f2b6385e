# A fixed bar across hole h2: the solid model rejects the first choice, and
# the plan takes h1 (JSON geometry_rejections). Read by tests/docs/check_schemas.py.
tenon: 1
units: mm
objects:
  plate:
    size: [20, 10, 2]
    fixed: true
    features:
      h1: {type: cylindrical-hole, diameter: 2, depth: 2, center: [-5, 0, 1], normal: h-axis}
      h2: {type: cylindrical-hole, diameter: 2, depth: 2, center: [5, 0, 1], normal: h-axis}
  bar:
    size: [4, 4, 1]
    fixed: true
    pose: {position: [5, 0, 1.5]}
    features:
      top: {type: rectangular-face, length: 4, width: 4, center: [0, 0, 0.5], normal: h-axis}
  peg:
    size: [6, 1.8, 1.8]
    pose: {position: [0, 20, 0.9]}
    features:
      tip: {type: cylindrical-shaft, diameter: 1.8, height: 6, center: [3, 0, 0], normal: l-axis}
tasks:
  - fit peg into plate
