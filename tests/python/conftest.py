"""Shared pytest fixtures: paths of the checkout, its build and the shared real data."""
import pytest

from amb_harness.paths import BUILD, ROOT, SHARED_DATA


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
