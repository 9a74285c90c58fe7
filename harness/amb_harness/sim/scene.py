"""What surrounds the robot in the simulated world: the table, the wall, a board, distractors, the lights."""
import math
from dataclasses import dataclass

DISTRACTORS = ("periodic", "pendulum", "random_box")


@dataclass(frozen=True)
class SceneOptions:
    """distractors: any of DISTRACTORS (an object moving periodically at its own frequency, a swinging
    pendulum, a person-sized box wandering at random behind the table); flicker: the lights flicker;
    table: a table in front of the robot; wall_distance_m: the wall behind the hand, as the distance
    from the robot's base origin along its x axis (forward); board: () for none, or (x, y, z, angle_rad),
    an upright flat board whose right-hand vertical edge (as the robot sees it) runs through (x, y, z) of
    the base frame, turned by angle_rad about that edge from facing the robot square on."""
    distractors: tuple = ()
    flicker: bool = False
    table: bool = True
    wall_distance_m: float = 1.8
    board: tuple = ()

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
        board = tuple(self.board) if isinstance(self.board, (tuple, list)) else (self.board,)
        if board and not (len(board) == 4 and all(isinstance(v, (int, float)) and math.isfinite(v) for v in board)
                          and abs(board[3]) < math.pi / 2):
            raise ValueError(f"SceneOptions.board: must be () or (x, y, z, angle_rad) with |angle| < pi/2, got {self.board}")
        object.__setattr__(self, "board", board)
