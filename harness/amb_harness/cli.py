"""The amb command line: one subcommand per module of amb_harness.commands."""
import argparse
import importlib
import pkgutil
import re
import sys

import amb_harness.commands

USAGE_EPILOG = """\
The first run of any command installs what is missing (Debian packages, .venv, the build).
Examples:
  ./amb demo                 the main job on the simulated robot, ending with a table of measured figures
  ./amb test                 build everything, run the C++ unit tests and pytest
  ./amb fixtures             generate every scenario of sim_fixtures/ into build/fixtures
  ./amb eval sim --json      accuracy against ground truth, one JSON object on the last line
  ./amb bench sim --json     speed and memory, side by side with the peer library
  ./amb report               collect the latest eval and bench results into out/report/
"""


def command_modules():
    """The modules of amb_harness.commands, in name order; each has HELP, add_arguments and run."""
    names = sorted(m.name for m in pkgutil.iter_modules(amb_harness.commands.__path__))
    return [importlib.import_module(f"amb_harness.commands.{name}") for name in names]


def build_parser():
    parser = argparse.ArgumentParser(
        prog="amb", description="amb: autonomous model building for robots",
        epilog=USAGE_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in command_modules():
        name = module.__name__.rsplit(".", 1)[1]
        command = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(command)
        command.set_defaults(run=module.run)
    return parser


def lists_as_values(argv):
    """'--init -0.9,0,...' as '--init=-0.9,0,...': argparse takes a list of numbers that starts with a minus
    for an option (a lone negative number it reads right)."""
    joined = []
    for token in argv:
        if joined and joined[-1].startswith("--") and "=" not in joined[-1] and re.fullmatch(r"-[\d.][\d.eE+-]*,[\d.,eE+-]*", token):
            joined[-1] = f"{joined[-1]}={token}"
        else:
            joined.append(token)
    return joined


def main(argv=None):
    parser = build_parser()
    args, extra = parser.parse_known_args(lists_as_values(sys.argv[1:] if argv is None else argv))
    if args.command is None:
        parser.print_help()
        return 2
    if extra and not getattr(args, "accepts_extra", False):
        parser.error(f"unrecognised arguments: {' '.join(extra)}")
    args.extra = extra
    try:
        return args.run(args) or 0
    except KeyboardInterrupt:
        print("amb: interrupted", file=sys.stderr)
        return 130
