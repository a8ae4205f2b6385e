# Huber's first example (appendix A of the paper): a light bulb fixture.
# Dimensions are the paper's; centres and normals are reconstructed so that
# the parts hang together. Where the appendix contradicts itself we keep its
# numbers and say so:
# - B's axis of symmetry runs along w (the appendix's "u-axis" is read as
#   w-axis): B1, the box end, faces +w and B2, the threaded end, faces -w.
#   B4's height of 3.1 can only run along w, so its normal is w-axis (the
#   appendix writes h-axis).
# - A1 (depth 2.4) runs through A; B2 (depth 2.7) runs through B.
# - B1, the box end (3.4 x 1.6), has a diagonal of 3.76, more than A3's
#   diameter of 3.6, yet the paper fits B1 into A3. The planner's profile
#   containment compares lengths at `nearly_equal` (0.05 by default) and
#   admits it, saying so in the trace; with nearly_equal 0.01 it would not.
# B is "an assembly of two subparts, one shaped like a cuboid and another
# shaped like a cylinder": its mesh has both, so that the geometric model
# knows what of B stands out of A3 once it is fitted.
# The flanges inside A3, the grooves beside B1 and the lip of D1 are hidden:
# the planner learns of them only through the (simulated) sensor of the
# distinguishing-feature heuristic.
tenon: 1
units: cm
objects:
  part-a:
    shape: cylinder
    size: [3.6, 3.6, 2.4]
    pose: {position: [0, 0, 1.2]}
    features:
      a1:   # smaller end of A
        type: cylindrical-hole
        diameter: 1.0
        depth: 2.4
        center: [0, 0, -1.2]
        normal: neg-h-axis
        adjacent: [a2]
      a2:   # threads at a1
        type: thread
        internal: true
        diameter: 1.0
        width: 0.5
        pitch: 0.1
        center: [0, 0, -1.2]
        normal: neg-h-axis
      a3:   # larger end of A
        type: cylindrical-hole
        diameter: 3.6
        depth: 2.0
        center: [0, 0, 1.2]
        normal: h-axis
        adjacent: [a4]
      a4:   # threads at a3
        type: thread
        internal: false
        diameter: 3.6
        width: 0.5
        pitch: 0.25
        center: [0, 0, 1.2]
        normal: h-axis
      a5:   # flange on the wall of a3
        type: rectangular-face
        length: 0.6
        width: 0.2
        center: [1.7, 0, 0.6]
        normal: neg-l-axis
        encompassing: a3
        hidden: true
        details: {kind: flange}
      a6:   # the flange across from a5
        type: rectangular-face
        length: 0.6
        width: 0.2
        center: [-1.7, 0, 0.6]
        normal: l-axis
        encompassing: a3
        hidden: true
        details: {kind: flange}
  part-b:
    shape: box-plus-cylinder
    size: [3.4, 3.1, 2.6]
    mesh: meshes/part-b.off   # the cuboid and the cylinder (meshes/make_meshes.py)
    pose: {position: [6, 0, 1.3]}
    features:
      b1:   # box end of B
        type: rectangular-face
        length: 3.4
        width: 1.6
        center: [0, 1.55, 0]
        normal: w-axis
      b2:   # other end of B
        type: cylindrical-hole
        diameter: 2.9
        depth: 2.7
        center: [0, -1.55, 0]
        normal: neg-w-axis
        adjacent: [b3]
      b3:   # threads at the end b2
        type: thread
        internal: false
        diameter: 2.9
        width: 1.3
        pitch: 0.4
        center: [0, -1.55, 0]
        normal: neg-w-axis
        adjacent: [b2, b4]
      b4:   # side of B
        type: cylindrical-surface
        diameter: 2.6
        height: 3.1
        center: [0, 0, 0]
        normal: w-axis
        adjacent: [b3]
      b5:   # groove on a smaller side of b1
        type: semi-cylindrical-depression
        diameter: 0.3
        depth: 0.2
        center: [1.7, 1.1, 0]
        normal: l-axis
        adjacent: [b1]
        hidden: true
        details: {kind: groove}
      b6:   # the groove across from b5
        type: semi-cylindrical-depression
        diameter: 0.3
        depth: 0.2
        center: [-1.7, 1.1, 0]
        normal: neg-l-axis
        adjacent: [b1]
        hidden: true
        details: {kind: groove}
  part-c:
    shape: cylinder
    size: [3.6, 3.6, 2.5]
    pose: {position: [12, 0, 1.25]}
    features:
      c1:   # wider end of C
        type: cylindrical-hole
        diameter: 3.6
        depth: 2.5
        center: [0, 0, 1.25]
        normal: h-axis
        adjacent: [c2]
      c2:   # threads at c1
        type: thread
        internal: true
        diameter: 3.6
        width: 0.5
        pitch: 0.25
        center: [0, 0, 1.25]
        normal: h-axis
      c3:   # narrower end of C
        type: cylindrical-hole
        diameter: 3.3
        depth: 2.5
        center: [0, 0, -1.25]
        normal: neg-h-axis
  part-d:
    shape: cylinder
    size: [3.5, 3.5, 1.4]
    pose: {position: [18, 0, 0.7]}
    features:
      d1:   # lip end of D
        type: cylindrical-hole
        diameter: 2.9
        depth: 1.4
        center: [0, 0, 0.7]
        normal: h-axis
        adjacent: [d2]
        overlapping: [d3]
      d2:   # threads at d1
        type: thread
        internal: true
        diameter: 2.9
        width: 1.3
        pitch: 0.4
        center: [0, 0, 0.7]
        normal: h-axis
        adjacent: [d1]
        overlapping: [d4]
      d3:   # other end of D
        type: cylindrical-hole
        diameter: 2.9
        depth: 1.4
        center: [0, 0, -0.7]
        normal: neg-h-axis
        adjacent: [d4]
        overlapping: [d1]
      d4:   # thread at d3
        type: thread
        internal: true
        diameter: 2.9
        width: 1.3
        pitch: 0.4
        center: [0, 0, -0.7]
        normal: neg-h-axis
        adjacent: [d3]
        overlapping: [d2]
      d5:   # the lip that juts from d1
        type: cylindrical-surface
        diameter: 3.5
        height: 0.1
        center: [0, 0, 0.65]
        normal: h-axis
        adjacent: [d1]
        hidden: true
        details: {kind: lip}
tasks:
  - fit part-b in part-a
  - thread part-c with part-a
  - thread part-d with part-b
order:
  - 1 precedes 2
  - 2 precedes 3
