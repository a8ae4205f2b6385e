# expect: object block.pose.position: a coordinate beyond the bound
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    pose: {position: [0, 2e9, 0]}
