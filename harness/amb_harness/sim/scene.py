"""What surrounds the robot in the simulated world: the table, the wall, distractors, the lights."""
import math
from dataclasses import dataclass

DISTRACTORS = ("periodic", "pendulum", "random_box")


@dataclass(frozen=True)
class SceneOptions:
    """distractors: any of DISTRACTORS (an object moving periodically at its own frequency, a swinging
    pendulum, a person-sized box wandering at random behind the table); flicker: the lights flicker;
    table: a table in front of the robot; wall_distance_m: the wall behind the hand, as the distance
    from the robot's base origin along its x axis (forward)."""
    distractors: tuple = ()
    flicker: bool = False
    table: bool = True
    wall_distance_m: float = 1.8

    def __post_init__(self):
        if isinstance(self.distractors, str):
            raise ValueError(f"SceneOptions.distractors: must be a sequence of names, got the string "
                             f"{self.distractors!r}; write ({self.distractors!r},)")
        distractors = tuple(self.distractors)
        for name in distractors:
            if name not in DISTRACTORS:
                raise ValueError(f"SceneOptions.distractors: unknown distractor {name!r}; "
                                 f"known: {', '.join(DISTRACTORS)}")
        if len(set(distractors)) != len(distractors):
            raise ValueError(f"SceneOptions.distractors: {distractors} names one twice")
        object.__setattr__(self, "distractors", distractors)
        if not isinstance(self.flicker, bool) or not isinstance(self.table, bool):
            raise ValueError("SceneOptions.flicker and SceneOptions.table: must be true or false")
        if not (isinstance(self.wall_distance_m, (int, float)) and math.isfinite(self.wall_distance_m)
                and 0.3 <= self.wall_distance_m <= 10.0):
            raise ValueError(f"SceneOptions.wall_distance_m: must be in [0.3, 10] m, got {self.wall_distance_m}")
