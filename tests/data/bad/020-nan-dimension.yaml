# expect: must be a finite number, found .nan
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: .nan
        center: [0, 0, 0.5]
        normal: h-axis
