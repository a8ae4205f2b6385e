# expect: class inheritance forms a cycle
tenon: 1
classes:
  a: {class: b, shape: box}
  b: {class: a}
objects:
  block:
    class: a
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
