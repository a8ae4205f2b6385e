# expect: "café" is not a name
tenon: 1
objects:
  café:
    size: [4, 2, 1]
