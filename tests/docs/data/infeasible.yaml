# A peg too wide for the only hole: `plan` proves it impossible (exit 1),
# and `access` has no verdict. Read by tests/docs/check_schemas.py.
tenon: 1
units: mm
objects:
  plate:
    size: [40, 40, 10]
    fixed: true
    features:
      top: {type: rectangular-face, length: 40, width: 40, center: [0, 0, 5], normal: h-axis, inclusive: [hole]}
      hole: {type: cylindrical-hole, diameter: 6, depth: 10, center: [0, 0, 5], normal: h-axis}
  peg:
    size: [30, 8, 8]
    pose: {position: [60, 0, 4]}
    features:
      shank: {type: cylindrical-shaft, diameter: 8, height: 30, center: [15, 0, 0], normal: l-axis}
tasks:
  - fit peg into plate
