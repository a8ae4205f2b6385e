# expect: expected a map
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    features:
      top: rectangular-face
