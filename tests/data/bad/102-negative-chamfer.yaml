# expect: feature block.h1.chamfer: must be 0 or more, found -0.5
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      h1:
        type: cylindrical-hole
        diameter: 1
        depth: 1
        chamfer: -0.5
        center: [0, 0, 0.5]
        normal: h-axis
