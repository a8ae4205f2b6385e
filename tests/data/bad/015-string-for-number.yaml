# expect: expected a number
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: four
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
