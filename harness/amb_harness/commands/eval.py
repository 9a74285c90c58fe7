"""amb eval NAME [--json]: accuracy against ground truth (see amb_harness.support.measurement)."""
from amb_harness.support import measurement

HELP, add_arguments, run = measurement.command("eval", "accuracy against ground truth (amb eval to list)")
