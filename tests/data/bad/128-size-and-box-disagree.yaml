# expect: object block.size: [4, 2, 1] does not agree with box [1, 5, 2]
tenon: 1
objects:
  block:
    box: [1, 5, 2]
    size: [4, 2, 1]
