"""How hard a simulated world is. `ideal`: the Kinect's noise pixel by pixel (sim/kinect.py) and links that go
exactly where their motors' profiles say. `real`: what a real Kinect adds (sim/kinect_device.py: correlated
noise, a fixed distortion pattern) and what a geared arm adds (sim/arm_errors.py: play and compliance, with
the robot's simulation.toml)."""
REALISM_LEVELS = ("ideal", "real")
# The level evals and benches run at unless told. It becomes `real` once the rest of a real device's
# errors are in (intrinsics the robot does not know exactly, lateral noise at edges, the colour camera's).
DEFAULT_REALISM = "ideal"


def check_realism(level):
    """level, or a one-line error naming the levels."""
    if level not in REALISM_LEVELS:
        raise ValueError(f"realism: must be one of {', '.join(REALISM_LEVELS)}, got {level!r}")
    return level
