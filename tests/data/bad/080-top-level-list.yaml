# expect: workspace: expected a map
- tenon: 1
- objects: {}
