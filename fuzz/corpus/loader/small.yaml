tenon: 1
objects:
  a: {size: [1,1,1], features: {f: {type: cylindrical-hole, diameter: 0.5, depth: 1}}}
  b: {size: [1,1,1], features: {g: {type: cylindrical-shaft, diameter: 0.5, height: 1}}}
tasks: [fit b into a]
order: ["1 precedes 1"]
relations:
  - {against: [a.f, b.g], offset: 0.1}
  - {distance: [a.f.center, b.g.center], value: 2}
