# expect: mesh: no such file
tenon: 1
objects:
  block:
    size: [4, 2, 1]
    mesh: meshes/no-such-part.stl
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
