"""amb fixtures: generate the scenarios of sim_fixtures/ into the cache under build/fixtures."""
import sys

HELP = "generate every scenario of sim_fixtures/ (or the named ones) into build/fixtures"


def add_arguments(parser):
    parser.add_argument("names", nargs="*", help="scenarios to generate (default: all)")
    parser.add_argument("--force", action="store_true", help="regenerate even when the cache is current")
    parser.add_argument("--list", action="store_true", help="list the scenarios and their cache state")


def run(args):
    from amb_harness.fixtures.generate import ensure_fixture, fixture_path
    from amb_harness.fixtures.scenario import ScenarioError, all_scenarios
    from amb_harness.support.build import ensure_built

    ensure_built()
    try:
        scenarios = all_scenarios()
    except ScenarioError as error:
        raise SystemExit(f"amb fixtures: {error}")
    known = {s.name: s for s in scenarios}
    unknown = [n for n in args.names if n not in known]
    if unknown:
        raise SystemExit(f"amb fixtures: no scenario named {', '.join(unknown)}; there are: {', '.join(known)}")
    chosen = [known[n] for n in args.names] if args.names else scenarios
    for scenario in chosen:
        path = fixture_path(scenario)
        if args.list:
            state = "cached" if (path / "meta.json").is_file() else "not generated"
            print(f"{scenario.name:18s} {state:14s} {scenario.description}")
            continue
        print(f"amb fixtures: {scenario.name}", file=sys.stderr)
        print(ensure_fixture(scenario, force=args.force))
    return 0
