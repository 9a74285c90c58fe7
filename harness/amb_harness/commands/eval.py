"""amb eval NAME [--json]: accuracy against ground truth (see amb_harness.measurement)."""
from amb_harness import measurement

HELP, add_arguments, run = measurement.command("eval", "accuracy against ground truth (amb eval to list)")
