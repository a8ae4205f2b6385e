# A 10 x 10 mm square bar and a 10.5 mm round hole: the size rule compares
# the bar's side with the diameter (10 <= 10.5); the bar's diagonal, 14.14,
# does not pass (issue 14 item 2). Infeasible.
tenon: 1
units: mm
objects:
  block:
    shape: block
    size: [40, 40, 20]
    fixed: true
    features:
      hole:
        type: cylindrical-hole
        diameter: 10.5
        depth: 20
        center: [0, 0, 10]
        normal: h-axis
  bar:
    shape: bar
    size: [50, 10, 10]
    pose: {position: [0, 60, 0]}
    features:
      end:
        type: rectangular-face
        length: 10
        width: 10
        center: [25, 0, 0]
        normal: l-axis
tasks:
  - fit bar into block
