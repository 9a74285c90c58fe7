"""The demo: the longest chain of layers that exists, run on the simulated robot, ending with a table of
measured figures. Each layer is a module here with TITLE and run(context) -> list of Figure; the layers run
in the order of LAYERS, each reading what the earlier ones left in the context."""
from dataclasses import dataclass


@dataclass
class Figure:
    layer: str
    name: str
    value: object
    unit: str = ""


LAYERS = ["wave_episode", "find_and_centre", "box", "hand_model", "kinematics"]
