# expect: object block.size: an extent of 1e200 is beyond the bound of lengths
tenon: 1
objects:
  block:
    size: [1e200, 1e200, 1e200]
