# expect: object block.friction: must lie in [0, 2], found 2.5
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    friction: 2.5
