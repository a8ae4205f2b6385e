# expect: unterminated quote
tenon: 1
objects:
  block:
    shape: "box
    size: [4, 2, 1]
