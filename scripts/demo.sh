#!/usr/bin/env bash
# The main job: set up, build, and plan the paper's three examples.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
for example in huber arbib torras; do
  echo "== tenon plan examples/$example.yaml"
  # Huber's example asks whether A4 stays accessible; without the geometric
  # model of the subassembly in this build, the answer is given here.
  build/src/cli/tenon plan "examples/$example.yaml" --answers yes
done
