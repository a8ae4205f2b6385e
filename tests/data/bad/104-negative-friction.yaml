# expect: object block.friction: must lie in [0, 2], found -0.1
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    friction: -0.1
