"""How hard a simulated world is. `ideal`: the Kinect's noise pixel by pixel (kinect.py) and joints that go
exactly where their profiles say. `real`: what a real Kinect adds (kinect_device.py: correlated noise, a
fixed distortion pattern) and, in time, what a geared arm adds."""
REALISM_LEVELS = ("ideal", "real")
# The level evals and benches run at unless told. It becomes `real` once the arm's errors (backlash,
# compliance) and the colour camera's are in; until then `real` is the Kinect's depth errors alone.
DEFAULT_REALISM = "ideal"


def check_realism(level):
    """level, or a one-line error naming the levels."""
    if level not in REALISM_LEVELS:
        raise ValueError(f"realism: must be one of {', '.join(REALISM_LEVELS)}, got {level!r}")
    return level
