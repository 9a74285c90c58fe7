"""amb report: the latest eval and bench results (build/results/) and the demo's images, as one page."""
import json
import shutil
from pathlib import Path

from amb_harness.measurement import RESULTS, format_value
from amb_harness.paths import OUT

HELP = "collect the latest eval and bench results and the demo images into out/report/index.md"


def add_arguments(parser):
    parser.add_argument("--out", default=str(OUT / "report"), help="report folder (default out/report)")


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
    demo = OUT / "demo"
    for image in sorted(demo.glob("*.png")) if demo.is_dir() else []:
        shutil.copy(image, out / image.name)
        lines += [f"## demo: {image.stem.replace('_', ' ')}", "", f"![{image.stem}]({image.name})", ""]
    (out / "index.md").write_text("\n".join(lines))
    print(out / "index.md")
    return 0
