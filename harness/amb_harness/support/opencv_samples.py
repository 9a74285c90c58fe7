"""Real sample images from Debian's opencv-doc package, fetched once into the build's cache.

The package is downloaded with `apt-get download` (no installation) and only the requested files of its
examples/data folder are extracted with dpkg-deb and tar. Nothing of it is committed; callers skip with
the message of SampleUnavailable when the download is impossible (no network, no apt).
"""
import shutil
import subprocess
import tempfile
from pathlib import Path

from amb_harness.support.paths import BUILD

PACKAGE = "opencv-doc"
DATA = Path("usr/share/doc/opencv-doc/examples/data")
CACHE = BUILD / "cache" / PACKAGE


class SampleUnavailable(RuntimeError):
    """The sample could not be fetched; the message says why."""


def sample_paths(*names):
    """The cached paths of examples/data/NAME (e.g. rubberwhale1.png), downloading the package once if any
    is missing."""
    missing = [name for name in names if not (CACHE / name).is_file()]
    if missing:
        _fetch(missing)
    return [CACHE / name for name in names]


def _fetch(names):
    for tool in ("apt-get", "dpkg-deb", "tar"):
        if shutil.which(tool) is None:
            raise SampleUnavailable(f"{tool} is not available to fetch {PACKAGE} ({', '.join(names)})")
    CACHE.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=CACHE) as scratch:
        download = subprocess.run(["apt-get", "download", PACKAGE], cwd=scratch, capture_output=True, text=True)
        debs = sorted(Path(scratch).glob(f"{PACKAGE}_*.deb"))
        if download.returncode != 0 or not debs:
            raise SampleUnavailable(f"apt-get download {PACKAGE} failed: {download.stderr.strip()[-300:]}")
        members = [f"./{DATA / name}" for name in names]
        tar = subprocess.Popen(["tar", "-x", "-C", scratch, *members], stdin=subprocess.PIPE, stderr=subprocess.PIPE)
        unpack = subprocess.run(["dpkg-deb", "--fsys-tarfile", str(debs[0])], stdout=tar.stdin)
        tar.stdin.close()
        if tar.wait() != 0 or unpack.returncode != 0:
            raise SampleUnavailable(f"{debs[0].name} lacks {names}: {tar.stderr.read().decode().strip()[-300:]}")
        for name in names:
            shutil.move(str(Path(scratch) / DATA / name), CACHE / name)
