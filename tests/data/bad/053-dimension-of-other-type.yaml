# expect: `depth` is not a dimension of a thread
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      f:
        type: thread
        internal: true
        diameter: 1
        width: 0.5
        pitch: 0.1
        depth: 0.5
        center: [0, 0, 0.5]
        normal: h-axis
