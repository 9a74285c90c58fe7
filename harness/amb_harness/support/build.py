"""The meson build in build/: configured once, brought up to date before every command that needs it."""
import os
import subprocess
import sys
from pathlib import Path

from amb_harness.support.paths import BINDINGS, BUILD, ROOT


def build_environment():
    """This interpreter's bin folder first on PATH, so meson and ninja are always the pinned ones from .venv
    (a build configured with one ninja and regenerated with another rebuilds everything); the selected
    build's amb_core first on PYTHONPATH, for the Python processes the commands start (pytest)."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(BINDINGS), env.get("PYTHONPATH", "")) if p)
    return env


def run(command, env=None, **kwargs):
    """Runs a command (in env, build_environment() by default) with its output on standard error; raises
    SystemExit with its code on failure."""
    result = subprocess.run(command, stdout=sys.stderr, env=env or build_environment(), **kwargs)
    if result.returncode != 0:
        raise SystemExit(f"amb: '{' '.join(map(str, command))}' failed with exit code {result.returncode}")


def ensure_debian_packages(package_list):
    """Installs what package_list (a setup/ list) names and this machine lacks, as ./amb installs its own
    list (setup/bootstrap.sh), for commands that need more than the default build (amb fuzz, amb test --cross,
    amb bench footprint)."""
    run(["bash", "-c", 'source "$AMB_ROOT/setup/bootstrap.sh" && amb_ensure_debian_packages "$1"', "bash",
         str(package_list)], env={**build_environment(), "AMB_ROOT": str(ROOT)})


def ensure_built():
    """Configures build/ when it is new and compiles what changed (a no-op when nothing did)."""
    if not (BUILD / "build.ninja").exists():
        print("amb: configuring the build in build/", file=sys.stderr)
        run([sys.executable, "-m", "mesonbuild.mesonmain", "setup", str(BUILD), str(ROOT)])
    run([sys.executable, "-m", "mesonbuild.mesonmain", "compile", "-C", str(BUILD)])
