# The control case of bearing-42-in-bore-41.yaml: the bore is 42 mm, an
# exact fit. The bearing touches the bore's wall all round and shares no
# volume with the housing, so the plan stands.
tenon: 1
units: mm
objects:
  housing:
    shape: box
    size: [80, 80, 20]
    fixed: true
    features:
      bore: {type: cylindrical-hole, diameter: 42, depth: 12, center: [0, 0, 10], normal: h-axis}
  bearing:
    shape: disc
    size: [42, 42, 12]
    pose: {position: [100, 0, 6]}
    features:
      inner: {type: cylindrical-hole, diameter: 20, depth: 12, center: [0, 0, 6], normal: h-axis}
      face: {type: circular-face, diameter: 40, center: [0, 0, -6], normal: neg-h-axis}
tasks:
  - fit bearing into housing
