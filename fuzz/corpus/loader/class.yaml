tenon: 1
classes:
  peg: {size: [4, 1, 1], features: {s: {type: cylindrical-shaft, diameter: 1, height: 4, normal: l-axis}}}
objects:
  p: {class: peg, features: {s: {diameter: 0.9}}}
