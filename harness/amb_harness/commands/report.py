"""amb report: the latest eval and bench results (build/results/), the thesis's figures redrawn from the
project's own runs (the amb_harness.figures modules) and the demo's images, as one page."""
import importlib
import json
import pkgutil
import shutil
import sys
from pathlib import Path

import amb_harness.figures
from amb_harness.support.measurement import format_value
from amb_harness.support.paths import OUT, RESULTS

HELP = "collect the latest results, redraw the thesis's figures and the demo images into out/report/index.md"


def add_arguments(parser):
    parser.add_argument("--out", default=str(OUT / "report"), help="report folder (default out/report)")
    parser.add_argument("--figures", default=None,
                        help="comma-separated figure groups to draw (default all: " + ", ".join(figure_groups()) + ")")
    parser.add_argument("--no-figures", action="store_true", help="only collect results and demo images")


def figure_groups():
    """The modules of amb_harness.figures, in name order."""
    return sorted(m.name for m in pkgutil.iter_modules(amb_harness.figures.__path__))


def run(args):
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    lines = ["# amb report", ""]
    results = sorted(RESULTS.glob("*.json")) if RESULTS.is_dir() else []
    if not results:
        lines += ["No results yet: run `./amb eval NAME` or `./amb bench NAME` first (`./amb eval` lists them).", ""]
    for path in results:
        record = json.loads(path.read_text())
        kind = path.stem.split("-", 1)[0]
        lines += [f"## {kind} {record['name']}", "", "| metric | value |", "|---|---|"]
        lines += [f"| {k} | {format_value(v)} |" for k, v in record["metrics"].items()]
        for peer, values in record.get("peers", {}).items():
            lines += [f"| {peer}: {k} | {format_value(v)} |" for k, v in values.items()]
        machine = record.get("machine", {})
        lines += ["", f"Measured on {machine.get('cpu', '?')} ({machine.get('cores', '?')} cores), "
                      f"libcore {machine.get('libcore', '?')}.", ""]
    if not args.no_figures:
        lines += draw_figures(out, selected_groups(args.figures))
    demo = OUT / "demo"
    for image in sorted(demo.glob("*.png")) if demo.is_dir() else []:
        shutil.copy(image, out / image.name)
        lines += [f"## demo: {image.stem.replace('_', ' ')}", "", f"![{image.stem}]({image.name})", ""]
    (out / "index.md").write_text("\n".join(lines))
    print(out / "index.md")
    return 0


def selected_groups(option):
    groups = figure_groups()
    if option is None:
        return groups
    chosen = [g.strip() for g in option.split(",") if g.strip()]
    unknown = [g for g in chosen if g not in groups]
    if unknown:
        raise SystemExit(f"amb report: unknown figure group(s) {', '.join(unknown)}; known: {', '.join(groups)}")
    return chosen


def draw_figures(out, groups):
    """Draw each figure group into out/ and return the report lines linking its images."""
    from amb_harness.support.build import ensure_built
    ensure_built()
    lines = []
    for group in groups:
        print(f"amb report: drawing the {group} figures", file=sys.stderr)
        module = importlib.import_module(f"amb_harness.figures.{group}")
        lines += [f"## figures: {group.replace('_', ' ')}", ""]
        for image in module.draw(out):
            lines += [f"![{image.stem}]({image.name})", ""]
    return lines
