#!/usr/bin/env bash
# The main job: set up, build, and plan the paper's three examples.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
for example in huber arbib torras; do
  echo "== tenon plan examples/$example.yaml"
  # Huber's question (is A4 still accessible once B1 is in A3?) is answered
  # on the geometric model of the subassembly: nobody is asked.
  build/src/tenon plan "examples/$example.yaml" </dev/null
done
echo "== tenon plan examples/huber.yaml --commands   (what the robot does, step by step)"
# The grasps are checked on the solid model: Huber's part-d ends inside
# part-c at step 3 (the example's primitive geometry), so no finger is clear
# there and the planner says so, step by step (exit 1; docs/commands.md).
build/src/tenon plan examples/huber.yaml --commands </dev/null || echo "(exit $?)"
echo "== tenon plan examples/arbib.yaml --commands"
build/src/tenon plan examples/arbib.yaml --commands </dev/null
echo "== tenon plan examples/flipped-peg-cell.yaml --commands   (a UR5e: the paths, with a regrasp)"
build/src/tenon plan examples/flipped-peg-cell.yaml --commands </dev/null
echo "== tenon access examples/huber.yaml --after 1 --feature part-a.a4"
build/src/tenon access examples/huber.yaml --after 1 --feature part-a.a4 </dev/null
echo "== tenon solve examples/peg-in-block.yaml"
build/src/tenon solve examples/peg-in-block.yaml
