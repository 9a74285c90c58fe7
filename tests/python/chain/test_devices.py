"""amb-host run as its own process on the simulated robot served as devices (runs/devices.py): EPOS drives on
a CAN socketpair, a live OpenNI2 camera through the project's driver, the lock-step clock. The chain builds
the hand model through these device paths alone; SIGTERM during a sweep and a node lost mid-sweep each end
with a clear error, the joints stopped, nothing outside the limits, the earlier layers' files intact."""
import shutil
from pathlib import Path

import pytest

from amb_harness.metrics.chain import score_hand_model
from amb_harness.runs.devices import devices_available, run_chain_on_devices, terminate_host
from amb_harness.support.paths import ROBOTS

pytestmark = pytest.mark.skipif(devices_available() is not None, reason=f"no devices here: {devices_available()}")

BERT = ROBOTS / "bert" / "bert.toml"
SEED = 70001
HAND_LAYERS = ("find_hand", "centre", "hand_model")
THESIS_RMS_MM = 4.0           # Sec. 4.3.3
REBUILD = ["hand_model.d_max_m=0.012"]  # a changed setting: the hand model is built again after --resume
FAULT_AT_FRAME = 150          # five seconds in: the joints are back where centre left them, the wrist turning


def contents(folder, prefixes):
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.name.startswith(prefixes)}


@pytest.fixture(scope="module")
def devices_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("devices") / "models"
    return run_chain_on_devices(BERT, SEED, False, folder, HAND_LAYERS, score=score_hand_model)


def test_amb_host_builds_the_hand_model_through_the_device_paths_alone(devices_run):
    assert devices_run.returncode == 0, devices_run.stderr
    assert devices_run.result["ok"], devices_run.result["reason"]
    assert [r["layer"] for r in devices_run.result["records"]] == list(HAND_LAYERS)
    assert devices_run.truth_reads_during_chain == 0
    assert devices_run.refused_commands == 0
    assert devices_run.scores["rms_mm"] < THESIS_RMS_MM
    assert set(devices_run.drive_states) == {"operation enabled"}
    assert "amb-host run: [hand_model] done: " in devices_run.stderr


def fault_once(fault):
    """An on_frame callback that applies fault(server, host process) once, at FAULT_AT_FRAME."""
    def on_frame(server, process):
        if server.frames_sent == FAULT_AT_FRAME:
            fault(server, process)
    return on_frame


def rerun_with_fault(devices_run, folder, fault):
    shutil.copytree(devices_run.folder, folder)
    kept = contents(folder, ("find_hand", "centre"))
    run = run_chain_on_devices(BERT, SEED, False, folder, HAND_LAYERS, REBUILD, resume=True,
                               on_frame=fault_once(fault))
    assert contents(folder, ("find_hand", "centre")) == kept
    assert [(r["layer"], r["status"], r["reused"]) for r in run.result["records"]] == [
        ("find_hand", "ok", True), ("centre", "ok", True), ("hand_model", "failed", False)]
    assert run.refused_commands == 0
    return run


def test_sigterm_during_a_sweep_quick_stops_every_joint_and_keeps_the_finished_layers(devices_run, tmp_path):
    run = rerun_with_fault(devices_run, tmp_path / "models", lambda server, process: terminate_host(process))
    assert run.returncode == 1
    assert run.records["hand_model"]["reason"] == "stopped on request"
    assert "the finished layers' files are kept in" in run.stderr
    assert set(run.drive_states) == {"quick stop active"}


def test_a_node_lost_mid_sweep_halts_the_host_naming_it(devices_run, tmp_path):
    run = rerun_with_fault(devices_run, tmp_path / "models", lambda server, process: server.drives.lose_node(6))
    assert run.returncode == 1
    assert run.records["hand_model"]["reason"].startswith("the robot halted: joint 6 (wrist_pronation, node 7): ")


def test_the_drives_and_amb_host_meet_on_a_vcan_interface_where_the_kernel_has_one(tmp_path):
    if not Path("/sys/class/net/vcan0").exists():
        pytest.skip("the kernel here has no vcan0 (ip link add vcan0 type vcan); the socketpair runs above")
    run = run_chain_on_devices(BERT, SEED, False, tmp_path / "models", ("find_hand",), can_interface="vcan0")
    assert run.returncode == 0, run.stderr
    assert run.records["find_hand"]["figures"]["outcome"] == "found"
