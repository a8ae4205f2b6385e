# Bad input: Huber's plan has no step 9 (exit 2, the error document).
- {step: 9, command: insert, fault: jam}
