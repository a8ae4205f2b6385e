# Arbib's example (appendix B of the paper): a circular plate with two holes
# and two identical pegs.
tenon: 1
units: cm
objects:
  part-e:
    shape: circular-plate
    size: [5.0, 5.0, 1.0]
    pose: {position: [0, 0, 0.5]}
    features:
      e1:
        type: circular-face
        diameter: 5.0
        center: [0, 0, 0.5]
        normal: h-axis
        inclusive: [e2, e3]
      e2:
        type: cylindrical-hole
        diameter: 0.5
        depth: 0.8
        center: [-1.25, 0, 0.5]
        normal: h-axis
      e3:
        type: cylindrical-hole
        diameter: 0.5
        depth: 0.8
        center: [1.25, 0, 0.5]
        normal: h-axis
  part-f:
    shape: cylinder
    size: [4.0, 0.5, 0.5]
    pose: {position: [0, 4, 0.25]}
    features:
      f1:
        type: cylindrical-surface
        diameter: 0.5
        height: 4.0
        center: [0, 0, 0]
        normal: l-axis
        adjacent: [f2, f3]
      f2:
        type: circular-face
        diameter: 0.5
        center: [2, 0, 0]
        normal: l-axis
      f3:
        type: circular-face
        diameter: 0.5
        center: [-2, 0, 0]
        normal: neg-l-axis
  part-g:
    shape: cylinder
    size: [4.0, 0.5, 0.5]
    pose: {position: [0, 6, 0.25]}
    features:
      g1:
        type: cylindrical-surface
        diameter: 0.5
        height: 4.0
        center: [0, 0, 0]
        normal: l-axis
        adjacent: [g2, g3]
      g2:
        type: circular-face
        diameter: 0.5
        center: [2, 0, 0]
        normal: l-axis
      g3:
        type: circular-face
        diameter: 0.5
        center: [-2, 0, 0]
        normal: neg-l-axis
# The paper gives these parts nominal sizes: every fit is line to line (no
# clearance) and no hole has a chamfer. In Whitney's quasi-static model such
# a fit takes a peg only when it arrives without lateral or angular error,
# so the robot here is an ideal one (docs/commands.md). Without this section
# `tenon plan --commands` says which step cannot be inserted and why.
robot:
  accuracy: {position: 0, angle: 0}
tasks:
  - fit part-f into part-e
  - fit part-g into part-e
order:
  - 1 precedes 2
