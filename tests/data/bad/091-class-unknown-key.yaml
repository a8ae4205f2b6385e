# expect: unknown key `colour`
tenon: 1
classes:
  plate: {colour: red}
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
