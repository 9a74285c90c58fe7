"""The behaviours' settings as the onboard chain reads them from a robot description's [behaviours] tables
(firmware_host/chain/behaviour_settings.hpp, through amb_core), defaults filled in: the harness keeps no
behaviour parameter of its own, and reads these only to draw and replay what a behaviour did."""
import tomllib

from amb_harness.support.core import amb_core


def behaviour_settings(description, overrides=""):
    """{table: {key: value}} for every layer's table (find_hand, centre, hand_model, kinematics)."""
    texts = amb_core.behaviour_settings(str(description.path), overrides)
    return {table: tomllib.loads(text)[table] for table, text in texts.items()}


# The thesis's own hand model (Sec. 4.2.3), every addition beyond it off, as overrides of the robot
# description's [behaviours.hand_model]: no normal smoothing, no sub-pixel matching, the frame's normals in
# the point-to-plane metric, no coarse phase, one ICP gate throughout, every
# point within d_max averaged into its surfel whatever its normal, the first model the whole box (not the
# wave's blocks), no removal of unconfirmed surfels nor of what stays behind the turning hand (neither from
# the model nor from the merges), no distal turns.
THESIS_HAND_MODEL = """[hand_model]
normal_smoothing_px = 0
subpixel_matching = false
model_normals = false
coarse_stride = 1
fine_max_distance_m = 0.0
predict_motion = false
confirm_count = 0
confirm_merges = 0
merge_normal_angle_deg = 0.0
left_behind_tolerance_m = 0.0
start_from_wave_blocks = false
static_tolerance_m = 0.0
distal_rounds = 0
"""


def hand_model_overrides(**values):
    """[hand_model] keys as override text (TOML), values in Python (bool, int, float)."""
    def toml(value):
        return str(value).lower() if isinstance(value, bool) else repr(value)
    return "[hand_model]\n" + "".join(f"{key} = {toml(value)}\n" for key, value in values.items())
