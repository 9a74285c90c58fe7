"""Shared by the kinematics tests."""
import numpy as np
import pytest


@pytest.fixture
def planar_chain():
    """Two hinges about z: 0.3 m to the elbow, 0.25 m on to the hand (libcore's chain, through amb_core)."""
    amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")
    chain = amb_core.Chain(2)
    hand = np.eye(4)
    hand[:3, 3] = [0.55, 0, 0]
    chain.set([amb_core.Joint("revolute", 0, np.array([0, 0, 1.0]), np.zeros(3)),
               amb_core.Joint("revolute", 1, np.array([0, 0, 1.0]), np.array([0.3, 0, 0]))], hand)
    return chain
