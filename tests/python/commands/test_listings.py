"""`amb eval` and `amb bench` without a name list every one with its description: each module of the evals
and benches packages is one that the listing can describe."""
import subprocess
import sys

import pytest

from amb_harness.support.measurement import available
from amb_harness.support.paths import ROOT


@pytest.mark.parametrize("kind", ["eval", "bench"])
def test_the_listing_names_every_one_with_its_description(kind):
    result = subprocess.run([sys.executable, "-m", "amb_harness", kind], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    listed = [line.split()[0] for line in result.stdout.splitlines() if line.strip()]
    assert listed == list(available(kind))
    assert all(len(line.split(maxsplit=1)) == 2 for line in result.stdout.splitlines() if line.strip())
