# expect: the file is not UTF-8 text (byte 0xff)
tenon: 1
units: mÿ
objects:
  block:
    size: [4, 2, 1]
    features:
      top:
        type: rectangular-face
        length: 4
        width: 2
        center: [0, 0, 0.5]
        normal: h-axis
