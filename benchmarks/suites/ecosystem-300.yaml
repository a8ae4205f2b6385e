# 300 runs over every family of `tenon generate` (benchmarks/README.md,
# "Ecosystem"): tenon bench benchmarks/suites/ecosystem-300.yaml -j 2 -o r.jsonl
suite: ecosystem-300
commands: [plan, access, commands]
runs:
  - {family: plates-and-pegs, sizes: [2, 4, 8], seeds: {from: 1, count: 15}}
  - {family: staples, sizes: [2, 4, 6], seeds: {from: 1, count: 15}}
  - {family: bolts, sizes: [2, 4, 6], seeds: {from: 1, count: 15}}
  - {family: mixed, sizes: [3, 6], seeds: {from: 1, count: 15}}
  - {family: symmetric, sizes: [2, 4, 6], seeds: {from: 1, count: 15}}
  - {family: pigeonholes, sizes: [2, 3, 4], seeds: {from: 1, count: 15}}
  - {family: clutter, sizes: [2, 4, 6], seeds: {from: 1, count: 15}}
