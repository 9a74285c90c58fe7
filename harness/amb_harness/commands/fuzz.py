"""amb fuzz [TARGET ...] [--seconds N] [--json]: runs the libFuzzer targets of fuzz/ (every parser of outside
input), each for N seconds on its committed inputs (fuzz/regressions/TARGET), the real files that fit it
(the robots' descriptions, ../shared/data's capture and scans) and what it found before (build-fuzz/corpus/,
kept between runs). The first run installs clang (setup/debian-packages-fuzz.txt) and configures build-fuzz/
with clang, AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer. An input that crashes a target or
breaks one of its properties is saved into fuzz/regressions/TARGET/, where `amb test` replays it from then on;
the command then fails, naming it."""
import json
import os
import re
import subprocess
import sys
import time

from amb_harness.support.argument_types import at_least_one
from amb_harness.support.build import build_environment, ensure_debian_packages
from amb_harness.support.build import run as run_build_step
from amb_harness.support.paths import ROOT, SHARED_DATA, robot_files

HELP = "run the parsers' libFuzzer targets (clang, ASan, UBSan) for a while each; report executions and coverage"

FUZZ_BUILD = ROOT / "build-fuzz"
FUZZ_SOURCES = ROOT / "fuzz"
REGRESSIONS = FUZZ_SOURCES / "regressions"
TARGETS = ("pcapng", "candump", "canopen_frames", "sdo", "robot_toml", "model_json", "ply", "png", "fixture_folder")
# Real files of the shape a target reads (read in place, never copied into the repository).
REAL_SEEDS = {
    "pcapng": lambda: sorted((SHARED_DATA / "epos_capture").glob("*.pcapng")),
    "robot_toml": robot_files,
    "ply": lambda: sorted((SHARED_DATA / "stanford_bunny").glob("*.ply")),
}
# Every sanitizer report ends the run as a crash the fuzzer saves.
SANITIZERS = {"ASAN_OPTIONS": "abort_on_error=1:detect_leaks=1",
              "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1"}
MAX_INPUT_BYTES = 65536  # longer seeds (the bunny scans) are cut to this: their headers and first rows


def add_arguments(parser):
    parser.add_argument("targets", nargs="*", metavar="TARGET", help=f"targets to run (default: all of {', '.join(TARGETS)})")
    parser.add_argument("--seconds", type=at_least_one, default=60, help="seconds of new inputs per target (default 60)")
    parser.add_argument("--json", action="store_true", help="one JSON line per target on standard output")


def run(args):
    unknown = [t for t in args.targets if t not in TARGETS]
    if unknown:
        print(f"amb fuzz: no target {', '.join(unknown)} (the targets: {', '.join(TARGETS)})", file=sys.stderr)
        return 1
    ensure_debian_packages(ROOT / "setup" / "debian-packages-fuzz.txt")
    ensure_fuzz_build()
    failed = []
    for target in args.targets or TARGETS:
        print(f"amb: fuzzing {target} for {args.seconds} s", file=sys.stderr, flush=True)
        result = fuzz(target, args.seconds)
        if args.json:
            print(json.dumps(result), flush=True)
        print(f"amb: {target}: {result['executions']} executions, {result['coverage_edges']} edges, "
              f"{result['corpus_inputs']} corpus inputs" +
              (f", CRASHED: {', '.join(result['crashes'])}" if result["crashes"] else ""), file=sys.stderr, flush=True)
        if result["crashes"] or result["exit_code"]:
            failed.append(target)
    if failed:
        print(f"amb: FAILED: {', '.join(failed)} (the inputs are in fuzz/regressions/; amb test replays them)",
              file=sys.stderr)
        return 1
    print("amb: no target crashed", file=sys.stderr)
    return 0


def ensure_fuzz_build():
    """build-fuzz/ configured with clang and libFuzzer once, then its fuzz targets brought up to date."""
    env = {**build_environment(), "CC": "clang-14", "CXX": "clang++-14"}
    if not (FUZZ_BUILD / "build.ninja").exists():
        print(f"amb: configuring the fuzz build in {FUZZ_BUILD.name}/", file=sys.stderr)
        run_build_step([sys.executable, "-m", "mesonbuild.mesonmain", "setup", str(FUZZ_BUILD), str(ROOT),
                        "-Dfuzz=enabled", "-Dpython=disabled", "-Dtests=disabled", "-Db_sanitize=address,undefined",
                        "-Db_lundef=false", "-Dbuildtype=debugoptimized"], env=env)
    run_build_step([sys.executable, "-m", "mesonbuild.mesonmain", "compile", "-C", str(FUZZ_BUILD),
                    *[f"fuzz/fuzz_{t}" for t in TARGETS]], env=env)


def fuzz(target, seconds):
    """One target's run: {target, seconds, executions, coverage_edges, features, corpus_inputs, crashes,
    exit_code}."""
    corpus = FUZZ_BUILD / "corpus" / target
    corpus.mkdir(parents=True, exist_ok=True)
    regressions = REGRESSIONS / target
    before = set(regressions.iterdir())
    seeds = [str(regressions), str(real_seeds(target))]
    started = time.monotonic()
    result = subprocess.run(
        [str(FUZZ_BUILD / "fuzz" / f"fuzz_{target}"), str(corpus), *seeds, f"-max_total_time={seconds}",
         f"-max_len={MAX_INPUT_BYTES}", "-timeout=10", "-rss_limit_mb=2048", "-print_final_stats=1",
         f"-artifact_prefix={regressions}/"],
        capture_output=True, text=True, errors="replace", env={**os.environ, **SANITIZERS}, cwd=FUZZ_BUILD)
    log = result.stderr
    crashes = sorted(p.name for p in set(regressions.iterdir()) - before)
    if crashes or result.returncode:
        print(log[-4000:], file=sys.stderr)
    return {"target": target, "seconds": round(time.monotonic() - started, 1),
            "executions": _stat(log, "number_of_executed_units"), "coverage_edges": _last(log, "cov"),
            "features": _last(log, "ft"), "corpus_inputs": sum(1 for _ in corpus.iterdir()),
            "crashes": crashes, "exit_code": result.returncode}


def real_seeds(target):
    """build-fuzz/seeds/TARGET: links to the real files that fit target (libFuzzer reads folders only)."""
    folder = FUZZ_BUILD / "seeds" / target
    folder.mkdir(parents=True, exist_ok=True)
    for link in folder.iterdir():
        link.unlink()
    for i, path in enumerate(REAL_SEEDS.get(target, lambda: [])()):
        (folder / f"{i:03d}-{path.name}").symlink_to(path.resolve())
    return folder


def _stat(log, name):
    found = re.findall(rf"stat::{name}:\s*(\d+)", log)
    return int(found[-1]) if found else 0


def _last(log, field):
    found = re.findall(rf"\b{field}: (\d+)", log)
    return int(found[-1]) if found else 0
