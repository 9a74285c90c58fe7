"""amb test: build everything, run the C++ unit tests (meson test) and the pytest suites."""
import subprocess
import sys

from amb_harness.build import build_environment, ensure_built
from amb_harness.paths import BUILD, ROOT

HELP = "build everything, run the C++ unit tests (GoogleTest via meson test) and pytest"


def add_arguments(parser):
    parser.add_argument("--cpp-only", action="store_true", help="run only the C++ unit tests")
    parser.add_argument("--python-only", action="store_true", help="run only pytest")
    parser.add_argument("pytest_args", nargs="*", help="extra arguments for pytest (after --)")


def run(args):
    ensure_built()
    failed = []
    if not args.python_only:
        print("amb: C++ unit tests (meson test)", file=sys.stderr)
        code = subprocess.run([sys.executable, "-m", "mesonbuild.mesonmain", "test", "-C", str(BUILD),
                               "--print-errorlogs", "--num-processes", "2"], env=build_environment()).returncode
        if code:
            failed.append("C++ unit tests")
    if not args.cpp_only:
        print("amb: Python tests (pytest)", file=sys.stderr)
        code = subprocess.run([sys.executable, "-m", "pytest", str(ROOT / "tests" / "python"), *args.pytest_args],
                              cwd=ROOT, env=build_environment()).returncode
        if code:
            failed.append("pytest")
    if failed:
        print(f"amb: FAILED: {', '.join(failed)}", file=sys.stderr)
        return 1
    print("amb: all tests passed", file=sys.stderr)
    return 0
