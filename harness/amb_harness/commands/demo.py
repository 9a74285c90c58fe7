"""amb demo: the main job on the built-in simulated robot, every layer that exists, then a table of
measured figures."""
import importlib
import sys
from pathlib import Path

from amb_harness.support.paths import OUT

HELP = "run the main job on the simulated robot (every layer that exists) and print the measured figures"


def add_arguments(parser):
    parser.add_argument("--out", default=str(OUT / "demo"), help="folder for the demo's images (default out/demo)")


def run(args):
    from amb_harness.demo import LAYERS
    from amb_harness.support.build import ensure_built

    ensure_built()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    context = {"out": out, "artifacts": []}
    figures = []
    for name in LAYERS:
        layer = importlib.import_module(f"amb_harness.demo.{name}")
        print(f"amb demo: {layer.TITLE}", file=sys.stderr)
        figures += layer.run(context)
    print_figures(figures)
    for path in context["artifacts"]:
        print(f"wrote {path}")
    return 0


def print_figures(figures):
    width = max(len(f.name) for f in figures)
    layer = None
    for figure in figures:
        if figure.layer != layer:
            layer = figure.layer
            print(f"\n{layer}")
        print(f"  {figure.name:<{width}}  {figure.value} {figure.unit}".rstrip())
    print()
