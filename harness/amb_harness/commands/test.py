"""amb test: build everything, run the C++ unit tests (meson test) and the pytest suites, and list every test
that was skipped with its reason. With CI=true a skip for anything the project installs fails the run
(amb_harness.support.skips says which skips a CI run allows). --sanitize builds the C++ (libcore, firmware_host,
amb-host and the unit tests, not the Python module) in build-sanitize/ with AddressSanitizer and
UndefinedBehaviorSanitizer and runs the C++ unit tests there, any sanitizer report failing its test. --cross
ARCH cross-compiles libcore and firmware_host without the optional features (cross/ARCH.ini) in build-ARCH/,
installing the toolchain and qemu-user first, and runs their unit tests under qemu-user."""
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from amb_harness.support.build import build_environment, ensure_built, ensure_debian_packages
from amb_harness.support.build import run as run_build_step
from amb_harness.support.paths import BUILD, ROOT
from amb_harness.support.skips import ci_failures, read_skips

CROSS_ARCHITECTURES = ("aarch64", "armhf")
HELP = "build everything, run the C++ unit tests (GoogleTest via meson test) and pytest, list what was skipped"


def add_arguments(parser):
    parser.add_argument("--cpp-only", action="store_true", help="run only the C++ unit tests")
    parser.add_argument("--python-only", action="store_true", help="run only pytest")
    parser.add_argument("--sanitize", action="store_true",
                        help="build the C++ with ASan and UBSan in build-sanitize/ and run its unit tests there")
    parser.add_argument("--cross", choices=CROSS_ARCHITECTURES, metavar="ARCH",
                        help="cross-compile libcore and firmware_host for ARCH (aarch64 or armhf) in build-ARCH/ "
                             "and run their unit tests under qemu-user")
    parser.add_argument("pytest_args", nargs="*",
                        help="extra arguments for pytest (after --); test paths among them run instead of tests/python")


SANITIZE_BUILD = ROOT / "build-sanitize"
# Every report fails the test it comes from; leaks are reported too.
SANITIZER_ENVIRONMENT = {"ASAN_OPTIONS": "abort_on_error=1:detect_leaks=1:strict_string_checks=1",
                         "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1"}


def run_sanitized():
    """The C++ unit tests built and run with AddressSanitizer and UndefinedBehaviorSanitizer."""
    if not (SANITIZE_BUILD / "build.ninja").exists():
        print(f"amb: configuring the sanitizer build in {SANITIZE_BUILD.name}/", file=sys.stderr)
        run_build_step([sys.executable, "-m", "mesonbuild.mesonmain", "setup", str(SANITIZE_BUILD), str(ROOT),
                        "-Db_sanitize=address,undefined", "-Db_lundef=false", "-Dpython=disabled",
                        # -O2 with line tables only (-g1): reports name file and line, and the build takes
                        # far less time than with full debug information.
                        "-Dbuildtype=plain", "-Doptimization=2", "-Dc_args=-g1", "-Dcpp_args=-g1"])
    run_build_step([sys.executable, "-m", "mesonbuild.mesonmain", "compile", "-C", str(SANITIZE_BUILD)])
    print("amb: C++ unit tests under AddressSanitizer and UndefinedBehaviorSanitizer", file=sys.stderr)
    code = subprocess.run([sys.executable, "-m", "mesonbuild.mesonmain", "test", "-C", str(SANITIZE_BUILD),
                           "--print-errorlogs", "--num-processes", "2", "--timeout-multiplier", "10"],
                          env={**build_environment(), **SANITIZER_ENVIRONMENT}).returncode
    print("amb: all sanitized tests passed" if code == 0 else "amb: FAILED: sanitized C++ unit tests", file=sys.stderr)
    return 1 if code else 0


# Under qemu-user the tests run several times slower than natively.
CROSS_TIMEOUT_MULTIPLIER = 10


def run_cross(architecture):
    """libcore and firmware_host cross-compiled for an ARM architecture, their unit tests run under qemu-user."""
    ensure_debian_packages(ROOT / "setup" / f"debian-packages-{architecture}.txt")
    build = ROOT / f"build-{architecture}"
    if not (build / "build.ninja").exists():
        print(f"amb: configuring the {architecture} cross build in {build.name}/", file=sys.stderr)
        run_build_step([sys.executable, "-m", "mesonbuild.mesonmain", "setup", str(build), str(ROOT),
                        "--cross-file", str(ROOT / "cross" / f"{architecture}.ini")])
    print(f"amb: compiling for {architecture} in {build.name}/", file=sys.stderr)
    run_build_step([sys.executable, "-m", "mesonbuild.mesonmain", "compile", "-C", str(build)])
    print(f"amb: C++ unit tests for {architecture} under qemu-user", file=sys.stderr)
    code = subprocess.run([sys.executable, "-m", "mesonbuild.mesonmain", "test", "-C", str(build),
                           "--print-errorlogs", "--num-processes", "2",
                           "--timeout-multiplier", str(CROSS_TIMEOUT_MULTIPLIER)], env=build_environment()).returncode
    print(f"amb: all {architecture} tests passed" if code == 0 else f"amb: FAILED: {architecture} C++ unit tests",
          file=sys.stderr)
    return 1 if code else 0


def run(args):
    if args.sanitize:
        return run_sanitized()
    if args.cross:
        return run_cross(args.cross)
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
    refused = ci_failures(skips) if os.environ.get("CI") == "true" else []
    if refused:
        failed.append(f"{len(refused)} skipped for what the project installs, which a CI run does not allow "
                      f"({'; '.join(f'{s.test}: {s.reason}' for s in refused)})")
    if failed:
        print(f"amb: FAILED: {', '.join(failed)}", file=sys.stderr)
        return 1
    print("amb: all tests passed", file=sys.stderr)
    return 0


def read_report(path):
    """The skips of a JUnit report that a run should have written (none when it wrote none: its failure
    is reported already)."""
    return read_skips(path) if Path(path).exists() else []
