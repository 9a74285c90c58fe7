"""Peer libraries that only benchmarks compare against, installed pinned into build/peers/<folder> (not
into .venv) by the first bench that needs them."""
import importlib
import os
import subprocess
import sys

from amb_harness.support.paths import BUILD

PEERS = BUILD / "peers"
OPEN3D_REQUIREMENT = "open3d-cpu==0.20.0"


def install_peer(requirement, folder, who, with_dependencies=False):
    """Installs requirement into build/peers/<folder> the first time (who, e.g. "bench icp", names who asks,
    for the progress line); returns the folder."""
    target = PEERS / folder
    marker = target / ".installed"
    if not marker.exists() or marker.read_text() != requirement:
        print(f"amb {who}: installing the peer {requirement} into {target}", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--upgrade", "--target", str(target),
                        *([] if with_dependencies else ["--no-deps"]), requirement], check=True, stdout=sys.stderr)
        marker.write_text(requirement)
    return target


def import_open3d(who):
    """Open3D, installed for `who` (the eval or bench, for the progress line) and run on one thread."""
    # One thread: Open3D runs its loops through OpenMP, which reads this when it starts.
    os.environ["OMP_NUM_THREADS"] = "1"
    folder = str(install_peer(OPEN3D_REQUIREMENT, "open3d", who, with_dependencies=True))
    if folder not in sys.path:
        sys.path.append(folder)  # after .venv, so the project's numpy is the one imported
    open3d = importlib.import_module("open3d")
    open3d.utility.set_verbosity_level(open3d.utility.VerbosityLevel.Error)
    return open3d
