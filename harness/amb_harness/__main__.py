"""Entry point of ./amb: python -m amb_harness COMMAND ..."""
import sys

from amb_harness.cli import main

sys.exit(main())
