# expect: task 1 "fit refill.nosuch into barrel.bore": `nosuch` is no feature of refill
tenon: 1
units: mm
objects:
  barrel:
    shape: cylinder
    size: [140, 10, 10]
    fixed: true
    features:
      bore: {type: cylindrical-hole, diameter: 3.2, depth: 130, center: [70, 0, 0], normal: l-axis}
  refill:
    shape: rod
    size: [135, 3, 3]
    pose: {position: [0, 20, 0]}
    features:
      rear: {type: circular-face, diameter: 3.0, center: [-67.5, 0, 0], normal: neg-l-axis}
      body: {type: cylindrical-shaft, diameter: 3.0, height: 130, center: [64.5, 0, 0], normal: l-axis}
tasks:
  - fit refill.nosuch into barrel.bore
