"""The demo: one chained run of the simulated robot (chain.py: every layer of the chain, each fed by the
ones before it), then the box of Ch. 6 in its own scene until boxes join the chain as a layer, ending with
a table of measured figures. Each part is a module here with TITLE and run(context) -> list of Figure."""
from dataclasses import dataclass


@dataclass
class Figure:
    layer: str
    name: str
    value: object
    unit: str = ""


LAYERS = ["chain", "box"]
