# expect: must lie in [0, 1), found -0.1
tolerances: {close_fit: -0.1}
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
