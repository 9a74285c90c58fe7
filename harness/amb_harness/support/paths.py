"""Where things are: the checkout, its build, the fixture cache and the shared real data."""
import os
import sys
from pathlib import Path

ROOT = Path(os.environ.get("AMB_ROOT", Path(__file__).resolve().parents[3]))
# AMB_BUILD_DIR selects another build folder (the default is build/).
BUILD = Path(os.environ.get("AMB_BUILD_DIR", ROOT / "build"))
# .venv's amb.pth puts build/bindings on the path; the amb_core of the selected build comes before it.
BINDINGS = BUILD / "bindings"
if str(BINDINGS) not in sys.path[:1]:
    sys.path.insert(0, str(BINDINGS))
FIXTURE_CACHE = BUILD / "fixtures"
RESULTS = BUILD / "results"  # the latest result of every eval and bench, for amb report
OUT = ROOT / "out"
ROBOTS = ROOT / "robots"


def robot_files():
    """Every robot description: robots/NAME/NAME.toml (a robot's folder holds other TOML files too, such
    as the simulator's simulation.toml)."""
    return sorted(p for p in ROBOTS.glob("*/*.toml") if p.stem == p.parent.name)
SCENARIOS = ROOT / "sim_fixtures"
# Real public data beside the checkout (../shared/data); tests skip with a message where it is absent.
SHARED_DATA = Path(os.environ.get("AMB_SHARED_DATA", ROOT.parent / "shared" / "data"))
# The onboard program and the OpenNI2 fixture driver in a build (this one unless another is given), and the
# script that runs a command with OpenNI2 seeing that driver.
WITH_FIXTURE_DRIVER = ROOT / "firmware_host" / "devices" / "openni2" / "with_fixture_driver.sh"


def amb_host(build=None):
    return (build or BUILD) / "firmware_host" / "app" / "amb-host"


def fixture_driver(build=None):
    return (build or BUILD) / "firmware_host" / "devices" / "openni2" / "libamb_fixture.so.0"
