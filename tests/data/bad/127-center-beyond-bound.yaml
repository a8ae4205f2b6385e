# expect: feature block.top.center: a coordinate beyond the bound
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top: {type: rectangular-face, length: 4, width: 2, center: [0, 0, 1e12], normal: h-axis}
