# A pen: a refill slides into the barrel's bore. Its rear end and its body
# fit the bore equally well (closeness of fit promotes both, nothing tells
# them apart), so the planner's choice between them is a tie: the plan must
# say so (issue 14 item 4). tests/planner/planner_regression_test.cpp.
tenon: 1
units: mm
objects:
  barrel:
    shape: cylinder
    size: [140, 10, 10]
    fixed: true
    features:
      bore:
        type: cylindrical-hole
        diameter: 3.2
        depth: 130
        center: [70, 0, 0]
        normal: l-axis
  refill:
    shape: rod
    size: [135, 3, 3]
    pose: {position: [0, 20, 0]}
    features:
      tip:
        type: cylindrical-shaft
        diameter: 1.0
        height: 3
        center: [67.5, 0, 0]
        normal: l-axis
      rear:
        type: circular-face
        diameter: 3.0
        center: [-67.5, 0, 0]
        normal: neg-l-axis
      body:
        type: cylindrical-shaft
        diameter: 3.0
        height: 130
        center: [64.5, 0, 0]
        normal: l-axis
tasks:
  - fit refill into barrel
