# expect: feature block.hole.diameter: must be greater than 0
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
        inclusive: [hole]
      hole:
        type: cylindrical-hole
        diameter: -1
        depth: 0.5
        center: [0, 0, 0.5]
        normal: h-axis
