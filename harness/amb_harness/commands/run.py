"""amb run: the chain of model building on the simulated robot, the counterpart of amb-host run on a
robot: the same C++ chain, the same models folder (every layer's files and run.jsonl)."""
import sys

from amb_harness.support.paths import OUT
from amb_harness.support.realism import DEFAULT_REALISM, REALISM_LEVELS

HELP = "build the models on the simulated robot: the chain of layers, as amb-host run does on a robot"
LAYERS = ("find_hand", "centre", "hand_model", "kinematics")


def add_arguments(parser):
    parser.add_argument("--robot", help="robot description (TOML; default robots/bert/bert.toml)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the simulated world (default 0)")
    parser.add_argument("--distractors", action="store_true", help="a world with the wave eval's distractors")
    parser.add_argument("--realism", choices=REALISM_LEVELS, default=DEFAULT_REALISM,
                        help=f"how hard the simulated world is (default {DEFAULT_REALISM}; "
                             "harness/amb_harness/support/realism.py)")
    parser.add_argument("--out", default=str(OUT / "run"), help="the models folder (default out/run)")
    parser.add_argument("--layers", help=f"the layers to run, comma-separated ({','.join(LAYERS)}; default all)")
    parser.add_argument("--resume", action="store_true",
                        help="reuse the layers of the folder's run.jsonl that finished with unchanged inputs "
                             "(the same --seed gives the same robot)")
    parser.add_argument("--set", action="append", default=[], metavar="TABLE.KEY=VALUE",
                        help="a [behaviours.TABLE] key for this run, VALUE in TOML (repeatable)")


def overrides_toml(settings):
    """--set TABLE.KEY=VALUE lines as TOML text (the chain checks the keys and values)."""
    text = ""
    for setting in settings:
        name, equals, value = setting.partition("=")
        table, dot, key = name.partition(".")
        if not (equals and dot and table and key and value):
            raise SystemExit(f"amb run: --set {setting}: must be TABLE.KEY=VALUE")
        text += f"[{table}]\n{key} = {value}\n"
    return text


def run(args):
    from amb_harness.runs.chain import run_chain, stderr_progress
    from amb_harness.support.build import ensure_built
    from amb_harness.support.robot_description import DEFAULT_ROBOT

    ensure_built()
    layers = args.layers.split(",") if args.layers else []
    try:
        chained = run_chain(args.robot or DEFAULT_ROBOT, args.seed, args.distractors, args.out, layers,
                            overrides_toml(args.set), resume=args.resume, progress=stderr_progress("amb run: "),
                            realism=args.realism)
    except ValueError as error:  # the chain could not start: the message says why
        raise SystemExit(f"amb run: {error}") from None
    for record in chained.result["records"]:
        status = "reused" if record["reused"] else record["status"]
        print(f"{record['layer']:<11} {status:<6} {record['reason']}  (robot {record['robot_time_s']:.1f} s)")
    if not chained.result["ok"]:
        print(f"amb run: {chained.result['failed_layer']} failed: {chained.result['reason']}; the finished layers' "
              f"files are kept in {args.out}", file=sys.stderr)
        return 1
    print(f"models in {args.out}")
    return 0
