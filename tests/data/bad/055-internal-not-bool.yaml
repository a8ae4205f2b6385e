# expect: expected true or false
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      f:
        type: thread
        internal: inside
        diameter: 1
        width: 0.5
        pitch: 0.1
        center: [0, 0, 0.5]
        normal: h-axis
