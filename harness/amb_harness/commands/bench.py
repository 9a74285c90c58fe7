"""amb bench NAME [--json]: speed and memory against a peer library (see amb_harness.support.measurement)."""
from amb_harness.support import measurement

HELP, add_arguments, run = measurement.command("bench", "speed and memory against the peer library (amb bench to list)")
