"""A GoogleTest program of the build run on a filter of its cases, each case's result read from its JSON report (the
C++ fault tests that amb eval canopen counts)."""
import json
import subprocess
import tempfile
from pathlib import Path

from amb_harness.support.paths import BUILD


def ran_and_passed(test):
    """Whether a test of GoogleTest's JSON report ran to its end without a failure (a skipped or disabled
    test did not: it proves nothing safe)."""
    return test.get("status") == "RUN" and test.get("result") == "COMPLETED" and "failures" not in test


def gtest_cases(test_filter, env=None):
    """The cases of the C++ firmware_host suite that test_filter selects, run, as GoogleTest's JSON report
    gives them (env: the environment to run it in, None: this one)."""
    program = BUILD / "tests" / "cpp" / "firmware_host" / "firmware_host_tests"
    with tempfile.TemporaryDirectory() as folder:
        report = Path(folder) / "report.json"
        subprocess.run([str(program), f"--gtest_filter={test_filter}", f"--gtest_output=json:{report}"],
                       capture_output=True, text=True, env=env)
        results = json.loads(report.read_text())
    return [t for suite in results["testsuites"] for t in suite["testsuite"]]
