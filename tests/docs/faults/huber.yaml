# Faults for the schema test of `tenon execute --json` (tests/docs/check_schemas.py):
# a feedback of each kind on Huber's plan, each repaired.
- {step: 1, command: insert, fault: jam}
- {step: 1, command: grasp, fault: slip}
- {step: 2, command: move, fault: drop}
- {step: 2, command: thread, fault: cross-thread}
