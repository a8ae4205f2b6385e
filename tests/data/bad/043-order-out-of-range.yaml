# expect: there is only 1 task
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    fixed: true
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
      hole:
        type: cylindrical-hole
        diameter: 0.5
        depth: 0.8
        center: [0, 0, 0.5]
        normal: h-axis
      nut:
        type: thread
        internal: true
        diameter: 0.5
        width: 0.3
        pitch: 0.1
        center: [1, 0, 0.5]
        normal: h-axis
  peg:
    size: [2, 0.5, 0.5]
    features:
      end:
        type: circular-face
        diameter: 0.5
        center: [-1, 0, 0]
        normal: neg-l-axis
      shaft:
        type: cylindrical-shaft
        diameter: 0.5
        height: 2
        center: [-1, 0, 0]
        normal: neg-l-axis
      bolt:
        type: thread
        internal: false
        diameter: 0.5
        width: 0.3
        pitch: 0.1
        center: [1, 0, 0]
        normal: l-axis
tasks:
  - fit peg into block
order:
  - 1 precedes 3
