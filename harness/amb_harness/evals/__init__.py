"""Evals: accuracy against ground truth. Each module has DESCRIPTION and measure(options)."""
