# expect: must be a finite number, found -.inf
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    pose: {position: [0, -.inf, 0]}
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
