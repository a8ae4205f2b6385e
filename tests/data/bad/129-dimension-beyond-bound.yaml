# expect: feature block.hole.depth: 1e15 is beyond the bound of lengths
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      hole: {type: cylindrical-hole, diameter: 0.5, depth: 1e15, center: [0, 0, 0.5], normal: h-axis}
