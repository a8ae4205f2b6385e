# expect: missing `type`
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      f:
        diameter: 1
        center: [0, 0, 0.5]
        normal: h-axis
