# expect: needs `depth`
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      f:
        type: cylindrical-hole
        diameter: 1
        center: [0, 0, 0.5]
        normal: h-axis
