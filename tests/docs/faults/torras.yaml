# A persistent jam on one hole of Torras's plate, a path obstacle and a blocked feature.
- {step: 1, command: double-insert, fault: jam, persistent: true}
- {step: 2, command: path, fault: obstacle, object: box, pose: {position: [0, 0, 5]}}
