"""amb bench NAME [--json]: speed and memory against a peer library (see amb_harness.measurement)."""
from amb_harness import measurement

HELP, add_arguments, run = measurement.command("bench", "speed and memory against the peer library (amb bench to list)")
