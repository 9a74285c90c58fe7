"""Shared pytest fixtures: paths of the checkout, its build and the shared real data; robot files to corrupt."""
import re
import shutil

import pytest

from amb_harness.support.paths import BUILD, ROBOTS, ROOT, SHARED_DATA


@pytest.fixture(scope="session")
def build_dir():
    if not (BUILD / "build.ninja").exists():
        pytest.fail("build/ is not configured: run the tests through ./amb test")
    return BUILD


@pytest.fixture(scope="session")
def repo_root():
    return ROOT


@pytest.fixture(scope="session")
def shared_data():
    if not SHARED_DATA.is_dir():
        pytest.skip(f"the shared real data folder {SHARED_DATA} is absent; these tests need it")
    return SHARED_DATA


@pytest.fixture
def robot_files(tmp_path):
    """copy_robot(robot, *others) copies robots/<robot>/ (and the folders its MJCF reads, others) under
    tmp_path and returns edit(pattern, replacement, file_name=None, count=1), which rewrites count matches
    in the copied file (the robot's TOML unless named) and returns the copied TOML's path."""
    def copy_robot(robot, *others):
        for name in (robot, *others):
            shutil.copytree(ROBOTS / name, tmp_path / name)
        toml = tmp_path / robot / f"{robot}.toml"

        def edit(pattern, replacement, file_name=None, count=1):
            path = tmp_path / robot / (file_name or toml.name)
            text, replaced = re.subn(pattern, replacement, path.read_text(), count=count, flags=re.M)
            assert replaced == count, f"{pattern!r} not found in {path.name}"
            path.write_text(text)
            return toml
        return edit
    return copy_robot
