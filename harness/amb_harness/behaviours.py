"""The behaviours' settings as the onboard chain reads them from a robot description's [behaviours] tables
(firmware_host/chain/behaviour_settings.hpp, through amb_core), defaults filled in: the harness keeps no
behaviour parameter of its own, and reads these only to draw and replay what a behaviour did."""
import tomllib


def behaviour_settings(description, overrides=""):
    """{table: {key: value}} for every layer's table (find_hand, centre, hand_model, kinematics)."""
    import amb_core  # built by the first amb command that needs it
    texts = amb_core.behaviour_settings(str(description.path), overrides)
    return {table: tomllib.loads(text)[table] for table, text in texts.items()}
