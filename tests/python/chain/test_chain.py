"""The chain on the simulated robot, through the onboard C++ (amb_core.run_chain): find_hand -> centre ->
hand_model, each layer fed by the ones before it; its models folder, --resume, and bad conditions that
each end with a clear error, no joint outside its limits and the earlier layers' files intact."""
import json
import shutil

import pytest

pytest.importorskip("mujoco")

from amb_harness.metrics.chain import score_chain  # noqa: E402
from amb_harness.runs.chain import NotingCamera, run_chain, simulated_devices  # noqa: E402
from amb_harness.sim.epos_robot import EposSimCamera, start_epos_robot  # noqa: E402
from amb_harness.sim.robot import SimRobot  # noqa: E402
from amb_harness.support.paths import ROBOTS  # noqa: E402

BERT = ROBOTS / "bert" / "bert.toml"
SEED = 70001
HAND_LAYERS = ["find_hand", "centre", "hand_model"]
# The thesis's hand model was within 4 mm of the scanned hand (Sec. 4.3.3).
THESIS_RMS_MM = 4.0


def contents(folder):
    return {path.name: path.read_bytes() for path in sorted(folder.iterdir())}


@pytest.fixture(scope="module")
def hand_run(tmp_path_factory):
    """The chain up to the hand model in one world, scored against its truth."""
    folder = tmp_path_factory.mktemp("chain") / "models"
    return run_chain(BERT, SEED, False, folder, HAND_LAYERS, score=score_chain)


def test_the_hand_layers_run_in_order_each_from_the_last_and_read_no_truth(hand_run):
    result = hand_run.result
    assert result["ok"], result["reason"]
    assert [r["layer"] for r in result["records"]] == HAND_LAYERS
    assert all(r["status"] == "ok" and not r["reused"] for r in result["records"])
    assert hand_run.truth_reads_during_chain == 0
    assert hand_run.refused_commands == 0
    records = hand_run.records
    assert records["find_hand"]["figures"]["outcome"] == "found"
    assert records["centre"]["figures"]["error_px"] < 20.0
    assert records["hand_model"]["figures"]["lost_frames"] == 0
    assert hand_run.scores["rms_mm"] < THESIS_RMS_MM


def test_the_models_folder_holds_every_layers_files_and_its_record(hand_run):
    folder = hand_run.folder
    lines = (folder / "run.jsonl").read_text().splitlines()
    assert [json.loads(line)["layer"] for line in lines] == HAND_LAYERS
    for record in map(json.loads, lines):
        for name in record["outputs"]:
            assert (folder / name).is_file(), name
        assert record["robot_time_s"] > 0 and len(record["readings"]) == 9
    # The peak resident set of the process running the chain, at each layer's end, only grows.
    peaks = [json.loads(line)["peak_rss_bytes"] for line in lines]
    assert 0 < peaks[0] <= peaks[1] <= peaks[2]
    import amb_core
    surfels = amb_core.read_surfel_ply(str(folder / "hand_model.ply"))
    assert len(surfels["radii"]) == hand_run.records["hand_model"]["figures"]["surfels"]
    assert not list(folder.glob("*.tmp"))


def test_resume_reuses_finished_layers_and_reruns_from_a_changed_setting(hand_run, tmp_path):
    folder = tmp_path / "models"
    shutil.copytree(hand_run.folder, folder)
    again = run_chain(BERT, SEED, False, folder, HAND_LAYERS, resume=True)
    assert again.result["ok"] and all(r["reused"] for r in again.result["records"])
    assert again.robot_time_s == 0
    changed = run_chain(BERT, SEED, False, folder, HAND_LAYERS, "[hand_model]\nd_max_m = 0.012\n", resume=True)
    assert changed.result["ok"], changed.result["reason"]
    assert [r["reused"] for r in changed.result["records"]] == [True, True, False]
    # The hand model was rebuilt where centre left the joints, from centre's box.
    assert changed.records["hand_model"]["figures"]["lost_frames"] == 0


def test_a_hand_out_of_view_fails_find_hand_after_its_second_episode(tmp_path):
    def devices(world):
        # The head turned away from the arm before anything runs: the wave moves nothing in view.
        robot, camera = simulated_devices(world)
        away = world.measured_positions()
        away[0] = robot.limits[0, 0] + 0.01
        world.command(away)
        while not world.is_settled():
            world.advance(0.1)
        return robot, camera

    run = run_chain(BERT, SEED, False, tmp_path / "models", HAND_LAYERS, devices=devices)
    assert not run.result["ok"]
    assert run.result["failed_layer"] == "find_hand"
    assert run.result["reason"].startswith("the hand was not found: ")
    assert len(run.records["find_hand"]["figures"]["episodes"]) == 2
    assert run.refused_commands == 0


class StoppingCamera(NotingCamera):
    """A camera whose stream stops after `frames` frames: every later grab fails as a device would."""

    def __init__(self, world, frames):
        super().__init__(world)
        self.frames = frames

    def grab(self):
        if len(self.noted) >= self.frames:
            raise OSError("the camera stopped streaming")
        return super().grab()


def test_a_camera_that_stops_mid_layer_fails_that_layer_and_keeps_the_earlier_files(hand_run, tmp_path):
    folder = tmp_path / "models"
    shutil.copytree(hand_run.folder, folder)
    kept = {name: data for name, data in contents(folder).items() if not name.startswith("hand_model")}
    run = run_chain(BERT, SEED, False, folder, HAND_LAYERS, "[hand_model]\nd_max_m = 0.012\n", resume=True,
                    devices=lambda world: (SimRobot(world), StoppingCamera(world, 100)))
    assert run.result["failed_layer"] == "hand_model"
    assert run.result["reason"] == "grab: OSError: the camera stopped streaming"
    assert run.refused_commands == 0
    now = contents(folder)
    for name, data in kept.items():
        if name != "run.jsonl":
            assert now[name] == data, name
    records = [json.loads(line) for line in (folder / "run.jsonl").read_text().splitlines()]
    assert [(r["layer"], r["status"], r["reused"]) for r in records] == [
        ("find_hand", "ok", True), ("centre", "ok", True), ("hand_model", "failed", False)]


def test_a_can_node_lost_mid_sweep_halts_the_robot_and_fails_the_layer(hand_run, tmp_path):
    folder = tmp_path / "models"
    shutil.copytree(hand_run.folder, folder)

    class LosingCamera(EposSimCamera):
        def grab(self):
            self.grabs = getattr(self, "grabs", 0) + 1
            if self.grabs == 60:  # two seconds into the first sweep (the neck's pan)
                self.robot.lose_node(0)
            return super().grab()

    def devices(world):
        robot = start_epos_robot(world)
        return robot, LosingCamera(world, robot)

    run = run_chain(BERT, SEED, False, folder, HAND_LAYERS + ["kinematics"], resume=True, devices=devices)
    assert run.result["failed_layer"] == "kinematics"
    # The first watchdog to miss the node names it: its positions gone stale, or its heartbeat.
    assert run.result["reason"].startswith("grab: RuntimeError: the robot halted: joint 0 (neck_pan, node 1): ")
    assert [r["reused"] for r in run.result["records"]] == [True, True, True, False]
    assert not (folder / "model.json").exists()


def test_a_corrupt_resume_folder_is_refused_naming_the_line_and_left_as_it_was(hand_run, tmp_path):
    folder = tmp_path / "models"
    shutil.copytree(hand_run.folder, folder)
    records = folder / "run.jsonl"
    records.write_text(records.read_text() + '{"layer": "kinematics", "status": "fin\n')
    before = contents(folder)
    with pytest.raises(ValueError, match=r"run.jsonl:4: not valid JSON$"):
        run_chain(BERT, SEED, False, folder, HAND_LAYERS, resume=True)
    assert contents(folder) == before


def test_a_folder_holding_a_run_is_refused_without_resume(hand_run):
    with pytest.raises(ValueError, match="holds a run already"):
        run_chain(BERT, SEED, False, hand_run.folder, HAND_LAYERS)
