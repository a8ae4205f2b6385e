# expect: task 2 "thread nut with bolt.thred": `thred` is no feature of bolt
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      hole: {type: cylindrical-hole, diameter: 0.5, depth: 0.5, center: [0, 0, 0.5], normal: h-axis}
  bolt:
    size: [2, 0.5, 0.5]
    pose: {position: [0, 5, 0]}
    features:
      end: {type: cylindrical-shaft, diameter: 0.5, height: 2, center: [-1, 0, 0], normal: neg-l-axis}
      thread: {type: thread, diameter: 0.5, width: 1, pitch: 0.1, internal: false, center: [1, 0, 0], normal: l-axis}
  nut:
    size: [1, 1, 0.4]
    pose: {position: [0, 10, 0]}
    features:
      thread: {type: thread, diameter: 0.5, width: 0.4, pitch: 0.1, internal: true, center: [0, 0, 0.2], normal: h-axis}
tasks:
  - fit bolt into block
  - thread nut with bolt.thred
