# expect: feature block.top.normal: its length overflows a double when normalised
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top: {type: rectangular-face, length: 4, width: 2, center: [0, 0, 0.5], normal: [1e308, 1e308, 0]}
