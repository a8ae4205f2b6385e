# expect: unknown feature type `round-hole`
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      f:
        type: round-hole
        diameter: 1
        depth: 1
        center: [0, 0, 0.5]
        normal: h-axis
