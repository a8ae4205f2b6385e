# expect: expected a list of 3 numbers, found 2
tenon: 1
objects:
  block:
    size: [4, 2]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
