"""Fixtures of the simulated-world tests: the BERT description and worlds that are always closed."""
import pytest

from amb_harness.sim import SimWorld
from amb_harness.support.robot_description import load_robot_description


@pytest.fixture(scope="session")
def description():
    return load_robot_description()


@pytest.fixture
def make_world(description):
    """make_world(**SimWorld keyword arguments) -> a world closed at the end of the test."""
    worlds = []

    def make(**kwargs):
        worlds.append(SimWorld(description, **kwargs))
        return worlds[-1]

    yield make
    for world in worlds:
        world.close()
