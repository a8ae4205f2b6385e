# Spatial relations for `tenon solve`: a collared peg in a fixed block.
tenon: 1
units: mm
objects:
  block:
    size: [40, 40, 20]
    fixed: true
    features:
      top: {type: rectangular-face, length: 40, width: 40, center: [0, 0, 10], normal: h-axis, inclusive: [bore]}
      bore: {type: cylindrical-hole, diameter: 10, depth: 15, center: [0, 0, 10], normal: h-axis}
  peg:
    box: [16, 16, 30]   # extents along the peg's own x, y, z: its axis is z
    pose: {position: [50, 20, 5], rotation: [0.7071068, 0.7071068, 0, 0]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 15, center: [0, 0, -15], normal: neg-h-axis}
      collar: {type: circular-face, diameter: 16, center: [0, 0, 0], normal: neg-h-axis}
relations:
  - opposed: [peg.tip, block.bore]
  - against: [peg.collar, block.top]
