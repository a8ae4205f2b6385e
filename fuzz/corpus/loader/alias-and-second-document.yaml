tenon: 1
objects:
  a: &x {box: [1, 5, 2]}
  b: *x
---
tenon: 1
