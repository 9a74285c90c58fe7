"""Running an eval or a bench by name and reporting it as one JSON object.

An eval (accuracy against ground truth) is a module of amb_harness.evals, a bench (speed and memory,
side by side with a peer library) a module of amb_harness.benches. Each has DESCRIPTION and
measure(options) -> {"metrics": {...}, "peers": {...}}. The result is printed as a table (and, with
--json, as one JSON object on the last line of standard output) and kept in build/results/ for amb report.
"""
import importlib
import json
import os
import pkgutil
import sys

from amb_harness.support.paths import RESULTS
from amb_harness.support.realism import DEFAULT_REALISM, REALISM_LEVELS

KINDS = {"eval": "amb_harness.evals", "bench": "amb_harness.benches"}


def available(kind):
    package = importlib.import_module(KINDS[kind])
    return sorted(m.name for m in pkgutil.iter_modules(package.__path__) if not m.name.startswith("_"))


def load(kind, name):
    names = available(kind)
    if name not in names:
        raise SystemExit(f"amb {kind}: no {kind} named '{name}'; there are: {', '.join(names)}")
    return importlib.import_module(f"{KINDS[kind]}.{name}")


def add_arguments(parser, kind):
    parser.add_argument("name", nargs="?", help=f"which {kind} to run (omit to list them)")
    parser.add_argument("--json", action="store_true", help="end standard output with one JSON object")
    parser.add_argument("--robot", help="robot description (TOML) to use instead of robots/bert/bert.toml")
    parser.add_argument("--seed", type=int, default=0, help="seed of the simulated world (default 0)")
    parser.add_argument("--realism", choices=REALISM_LEVELS, default=DEFAULT_REALISM,
                        help=f"how hard the simulated world is (default {DEFAULT_REALISM}): ideal, the Kinect's noise "
                             "pixel by pixel and rigid links; real, with a real Kinect's correlated noise and fixed "
                             "distortion and the arm's play and compliance too "
                             "(harness/amb_harness/support/realism.py)")
    parser.add_argument("--devices", action="store_true",
                        help="eval chain: amb-host runs the chain as its own process, the simulated robot served "
                             "to it as devices (CAN drives, a live OpenNI2 camera, a lock-step clock)")
    parser.add_argument("--cluster", metavar="tcp://HOST:PORT",
                        help="run the independent runs (scenes, worlds) on the workers of this Dask scheduler "
                             "instead of local processes; the figures are the same (support/executor.py)")


def run(kind, args):
    from amb_harness.support import machine  # the modules measured and described need the build
    from amb_harness.support.build import ensure_built
    ensure_built()
    if not args.name:
        for name in available(kind):
            print(f"{name:12s} {load(kind, name).DESCRIPTION}")
        return 0
    module = load(kind, args.name)
    if args.cluster:
        os.environ["AMB_CLUSTER"] = args.cluster
    result = module.measure(args)
    record = {"name": args.name, "metrics": result["metrics"], "peers": result.get("peers", {}),
              "machine": machine.describe()}
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / f"{kind}-{args.name}.json").write_text(json.dumps(record, indent=2) + "\n")
    print_table(kind, record)
    if args.json:
        print(json.dumps(record, sort_keys=False))
    return 0


def print_table(kind, record):
    rows = [(k, v) for k, v in record["metrics"].items()]
    rows += [(f"peer {peer}: {k}", v) for peer, values in record["peers"].items() for k, v in values.items()]
    width = max((len(k) for k, _ in rows), default=10)
    print(f"amb {kind} {record['name']}")
    for key, value in rows:
        print(f"  {key:<{width}}  {format_value(value)}")
    sys.stdout.flush()


def format_value(value):
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def command(kind, help_text):
    """HELP, add_arguments and run of the amb subcommand for one kind."""
    return help_text, (lambda parser: add_arguments(parser, kind)), (lambda args: run(kind, args))
