"""Metrics: a result of the robot's against the simulator's truth, computed the same way wherever it is
measured (evals, the demo, tests)."""
