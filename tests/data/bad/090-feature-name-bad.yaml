# expect: is not a name
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top face:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
