# expect: `size` is missing and cannot be derived
tenon: 1
objects:
  block:
    shape: box
