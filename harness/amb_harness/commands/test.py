"""amb test: build everything, run the C++ unit tests (meson test) and the pytest suites, and list every test
that was skipped with its reason. With CI=true a skip for anything the project installs fails the run
(amb_harness.skips says which skips a CI run allows)."""
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from amb_harness.build import build_environment, ensure_built
from amb_harness.paths import BUILD, ROOT
from amb_harness.skips import ci_failures, read_skips

HELP = "build everything, run the C++ unit tests (GoogleTest via meson test) and pytest, list what was skipped"


def add_arguments(parser):
    parser.add_argument("--cpp-only", action="store_true", help="run only the C++ unit tests")
    parser.add_argument("--python-only", action="store_true", help="run only pytest")
    parser.add_argument("pytest_args", nargs="*",
                        help="extra arguments for pytest (after --); test paths among them run instead of tests/python")


def run(args):
    ensure_built()
    failed, skips = [], []
    with tempfile.TemporaryDirectory() as folder:
        if not args.python_only:
            print("amb: C++ unit tests (meson test)", file=sys.stderr)
            code = subprocess.run([sys.executable, "-m", "mesonbuild.mesonmain", "test", "-C", str(BUILD),
                                   "--print-errorlogs", "--num-processes", "2"], env=build_environment()).returncode
            if code:
                failed.append("C++ unit tests")
            skips += read_report(BUILD / "meson-logs" / "testlog.junit.xml")
        if not args.cpp_only:
            print("amb: Python tests (pytest)", file=sys.stderr)
            report = Path(folder) / "pytest.junit.xml"
            given_paths = any((ROOT / a.split("::")[0]).exists() for a in args.pytest_args if not a.startswith("-"))
            tests = [] if given_paths else [str(ROOT / "tests" / "python")]
            code = subprocess.run([sys.executable, "-m", "pytest", *tests, "-rs", f"--junitxml={report}", *args.pytest_args],
                                  cwd=ROOT, env=build_environment()).returncode
            if code:
                failed.append("pytest")
            skips += read_report(report)
    for skip in skips:
        print(f"amb: skipped {skip.test}: {skip.reason}", file=sys.stderr)
    print(f"amb: {len(skips)} tests skipped", file=sys.stderr)
    if os.environ.get("CI") == "true" and ci_failures(skips):
        failed.append(f"{len(ci_failures(skips))} skipped for what the project installs, which a CI run does not allow "
                      f"({'; '.join(f'{s.test}: {s.reason}' for s in ci_failures(skips))})")
    if failed:
        print(f"amb: FAILED: {', '.join(failed)}", file=sys.stderr)
        return 1
    print("amb: all tests passed", file=sys.stderr)
    return 0


def read_report(path):
    """The skips of a JUnit report that a run should have written (none when it wrote none: its failure
    is reported already)."""
    return read_skips(path) if Path(path).exists() else []
