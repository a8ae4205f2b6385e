# A 3 mm round pin and an 8 x 2 mm slot: the paper's size rule compares the
# largest extents (3 <= 8) and would admit it; the pin's diameter does not
# pass the slot's 2 mm width (issue 14 item 2). Infeasible.
tenon: 1
units: mm
objects:
  plate:
    shape: plate
    size: [30, 20, 5]
    fixed: true
    features:
      slot:
        type: rectangular-hole
        length: 8
        width: 2
        depth: 5
        center: [0, 0, 2.5]
        normal: h-axis
  peg:
    shape: cylinder
    size: [20, 3, 3]
    pose: {position: [0, 30, 0]}
    features:
      pin:
        type: cylindrical-shaft
        diameter: 3
        height: 20
        center: [10, 0, 0]
        normal: l-axis
tasks:
  - fit peg into plate
