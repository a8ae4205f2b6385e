# expect: must be a finite number, found .inf
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: .inf
        center: [0, 0, 0.5]
        normal: h-axis
