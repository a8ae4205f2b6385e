# expect: must be greater than 0, found 0
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 0
        center: [0, 0, 0.5]
        normal: h-axis
