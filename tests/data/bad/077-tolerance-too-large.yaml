# expect: must lie in [0, 1), found 1.5
tolerances: {nearly_equal: 1.5}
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
