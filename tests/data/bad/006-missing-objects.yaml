# expect: missing `objects`
tenon: 1
units: mm
