# Huber's first example (appendix A of the paper, examples/huber.yaml) in a
# robot cell (docs/motion.md): the same parts, features and instructions, a
# UR5e on the table at the origin and a gripper sized in cm. The parts lie
# in a row 40 cm in front of the arm, 20 cm apart (a UR5e's links are 8 cm
# across and its palm as wide as the gripper's opening, so Huber's 6 cm
# spacing leaves no room for a wrist between them), all within reach (41
# to 50 cm from the base; the arm reaches 85). A feeder presents part-a and
# part-c upside down, the way each goes onto its receiver (a3 and c1
# facing the table), so that neither turns over between its pick and its
# final pose: turned over, a part this small needs a regrasp, and with
# these parts none of the placements on the table lets the wrist reach
# both transfers (docs/motion.md, "The examples with an arm").
# The commands turn part-b so that b1 faces up (section 4.7's subgoal 2)
# and keep it resting on the table; `tenon plan examples/huber-cell.yaml
# --commands` gives every step its grasp (held in the upper half of the
# part, as with any arm) and its path.
tenon: 1
units: cm
objects:
  part-a:
    shape: cylinder
    size: [3.6, 3.6, 2.4]
    pose: {position: [-30, 40, 1.2], rotation: [0, 1, 0, 0]}   # upside down: a3 faces the table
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
    pose: {position: [-10, 40, 1.3]}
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
    pose: {position: [10, 40, 1.25], rotation: [0, 1, 0, 0]}   # upside down: c1 faces the table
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
    pose: {position: [30, 40, 0.7]}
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
robot:
  arm: ur5e
  base: {position: [0, 0, 0], rotation: [1, 0, 0, 0]}
  gripper:              # cm and N
    opening: [0, 8.5]
    finger: [2, 0.8, 4]
    force: [5, 140]
    friction: 0.8
