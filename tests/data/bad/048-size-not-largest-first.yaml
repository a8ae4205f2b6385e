# expect: largest first
tenon: 1
objects:
  block:
    size: [1, 2, 4]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
