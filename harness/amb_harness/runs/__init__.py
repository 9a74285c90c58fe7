"""Runs of the robot's behaviours on the simulated robot, one module per kind of run, each returning what
the run produced for the metrics, evals, demo and figures to use."""
