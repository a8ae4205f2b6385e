# expect: object block.mass: must be greater than 0, found -3
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    mass: -3
