// The solver library; see solver/include/tenon/solver.
