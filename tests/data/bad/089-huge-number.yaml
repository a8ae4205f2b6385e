# expect: must be a finite number, found 1e999
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 1e999
        center: [0, 0, 0.5]
        normal: h-axis
