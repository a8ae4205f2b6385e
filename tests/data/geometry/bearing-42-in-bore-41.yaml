# A 42 mm bearing and a housing whose bore is 41 mm (issue 14 item 3). The
# bearing's end face is 40 mm across (its outer edge is chamfered), so the
# FIT size rule, which compares the two features, passes it; the bearing's
# body would penetrate the bore's wall by 0.5 mm all round. With geometry on
# the plan is rejected by the interference check: infeasible, naming both.
tenon: 1
units: mm
objects:
  housing:
    shape: box
    size: [80, 80, 20]
    fixed: true
    features:
      bore: {type: cylindrical-hole, diameter: 41, depth: 12, center: [0, 0, 10], normal: h-axis}
  bearing:
    shape: disc
    size: [42, 42, 12]
    pose: {position: [100, 0, 6]}
    features:
      inner: {type: cylindrical-hole, diameter: 20, depth: 12, center: [0, 0, 6], normal: h-axis}
      face: {type: circular-face, diameter: 40, center: [0, 0, -6], normal: neg-h-axis}
tasks:
  - fit bearing into housing
