"""Peer libraries that only benchmarks compare against, installed pinned into build/peers/<folder> (not
into .venv) by the first bench that needs them."""
import subprocess
import sys

from amb_harness.support.paths import BUILD

PEERS = BUILD / "peers"


def install_peer(requirement, folder, bench, with_dependencies=False):
    """Installs requirement into build/peers/<folder> the first time (bench names who asks, for the
    progress line); returns the folder."""
    target = PEERS / folder
    marker = target / ".installed"
    if not marker.exists() or marker.read_text() != requirement:
        print(f"amb bench {bench}: installing the peer {requirement} into {target}", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--upgrade", "--target", str(target),
                        *([] if with_dependencies else ["--no-deps"]), requirement], check=True, stdout=sys.stderr)
        marker.write_text(requirement)
    return target
