# Torras's example (appendix C of the paper): a plate with six holes and
# three parts double-inserted into it. Figure 8 is missing from the text, so
# the hole layout is reconstructed (docs/paper-reproduction.md): H2,
# the large hole, at the centre; H3..H6 at 60 degree steps on a circle of
# radius 1.5 about it; H7 at 90 degrees from both H6 and H3. The pegs of I, J
# and K stand 1.5 apart, so that J and K are exactly 2.0 long.
# The appendix gives each peg a height of 2.0, more than its part's height:
# we keep the numbers. I's pegs run through its box (2.0 high, as tall as
# they are), so the box is only their envelope (docs/geometry.md). J and K
# are bars with two pegs standing out of one long side: each peg's free end
# is 2.0 out from the bar's 2.0 x 0.5 face, so the bar rests 1.0 above the
# plate when the pegs are in. Standing on that face, the bars are 0.5 thick
# over the plate: lying flat (1.5 wide) over H3-H4 and H5-H6 they would meet
# each other at their inner corners and rest on I1's end. J2 and K2, the
# round surfaces the gripper holds, are the bars' rounded top edge (as thick
# as the bar), 0.5 above its centre: 3.34 from each peg, farther than any
# two holes are apart (3.0 at most). At the centre, 2.85 from a peg, they
# would nearly match H4-H7 and H5-H7 (2.90) and give the planner candidates
# the paper does not list.
tenon: 1
units: cm
objects:
  part-h:
    shape: rectangular-plate
    size: [6.0, 6.0, 1.0]
    fixed: true
    pose: {position: [0, 0, 0.5]}
    features:
      h1:
        type: rectangular-face
        length: 6.0
        width: 6.0
        center: [0, 0, 0.5]
        normal: h-axis
        inclusive: [h2, h3, h4, h5, h6, h7]
      h2:
        type: cylindrical-hole
        diameter: 2.0
        depth: 1.0
        center: [0, 0, 0.5]
        normal: h-axis
      h3:
        type: cylindrical-hole
        diameter: 0.5
        depth: 1.0
        center: [1.5, 0, 0.5]
        normal: h-axis
      h4:
        type: cylindrical-hole
        diameter: 0.5
        depth: 1.0
        center: [0.75, 1.299038105676658, 0.5]
        normal: h-axis
      h5:
        type: cylindrical-hole
        diameter: 0.5
        depth: 1.0
        center: [-0.75, 1.299038105676658, 0.5]
        normal: h-axis
      h6:
        type: cylindrical-hole
        diameter: 0.5
        depth: 1.0
        center: [-1.5, 0, 0.5]
        normal: h-axis
      h7:
        type: cylindrical-hole
        diameter: 0.5
        depth: 1.0
        center: [0, -1.5, 0.5]
        normal: h-axis
  part-i:
    size: [3.0, 2.0, 2.0]
    pose: {position: [0, 6, 1]}
    features:
      i1:
        type: cylindrical-shaft
        diameter: 2.0
        height: 2.0
        center: [-0.5, 0, -1.0]
        normal: neg-h-axis
        adjacent: [i2]
      i2:
        type: cylindrical-surface
        diameter: 0.5
        height: 0.5
        center: [0.25, 0, 0]
        normal: l-axis
        adjacent: [i3]
      i3:
        type: cylindrical-shaft
        diameter: 0.5
        height: 2.0
        center: [1.0, 0, -1.0]
        normal: neg-h-axis
  part-j:
    size: [2.0, 1.5, 0.5]
    pose: {position: [0, 10, 0.25]}
    features:
      j1: {type: cylindrical-shaft, diameter: 0.5, height: 2.0, center: [-0.75, -2.75, 0], normal: neg-w-axis, adjacent: [j2]}
      j2: {type: cylindrical-surface, diameter: 0.5, height: 0.5, center: [0, 0.5, 0], normal: l-axis, adjacent: [j3]}
      j3: {type: cylindrical-shaft, diameter: 0.5, height: 2.0, center: [0.75, -2.75, 0], normal: neg-w-axis}
  part-k:
    size: [2.0, 1.5, 0.5]
    pose: {position: [0, 14, 0.25]}
    features:
      k1: {type: cylindrical-shaft, diameter: 0.5, height: 2.0, center: [-0.75, -2.75, 0], normal: neg-w-axis, adjacent: [k2]}
      k2: {type: cylindrical-surface, diameter: 0.5, height: 0.5, center: [0, 0.5, 0], normal: l-axis, adjacent: [k3]}
      k3: {type: cylindrical-shaft, diameter: 0.5, height: 2.0, center: [0.75, -2.75, 0], normal: neg-w-axis}
# The paper gives these parts nominal sizes: every fit is line to line (no
# clearance) and no hole has a chamfer. In Whitney's quasi-static model such
# a fit takes a peg only when it arrives without lateral or angular error,
# so the robot here is an ideal one (docs/commands.md). Without this section
# `tenon plan --commands` says which step cannot be inserted and why.
robot:
  accuracy: {position: 0, angle: 0}
tasks:
  - double-insert part-i into part-h
  - double-insert part-j into part-h
  - double-insert part-k into part-h
order:
  - 1 precedes 2
  - 2 precedes 3
