"""The CANopen stack against references it did not write: Wireshark's dissection of a real EPOS capture and
python-canopen (a separate implementation) as master and as slave, both over the socketpair transport."""
import os

import pytest

from amb_harness.metrics import canopen_capture
from amb_harness.runs import canopen_peer, gtest_cases


@pytest.fixture(scope="module")
def python_canopen():
    import canopen  # pinned in setup/requirements.txt
    return canopen


@pytest.fixture(scope="module")
def capture(shared_data, build_dir):
    path = shared_data / "epos_capture" / "canopen_ok.pcapng"
    if not path.exists():
        pytest.skip(f"the shared real data's EPOS capture {path} is absent")
    return path


def test_decoding_of_the_real_capture_matches_wireshark_on_every_frame(capture):
    ours = canopen_capture.decode_with_amb_host(capture)
    theirs = canopen_capture.parse_wireshark(capture.with_name("canopen_ok.wireshark.txt"))
    assert len(theirs) == 149
    matched, differences = canopen_capture.compare_with_wireshark(ours, theirs)
    assert differences == []
    assert matched == 149
    statusword = ours[130]  # frame 131: node 1 answers the statusword read with 0x0140
    assert (statusword["command"], statusword["index"], statusword["data"]) == ("Initiate upload response", 0x6041, "40010000")


def test_python_canopen_master_drives_our_simulated_epos_to_a_profile_move(build_dir, python_canopen):
    result = canopen_peer.python_canopen_drives_simulated_epos(python_canopen, target=20000)
    assert result["device_type"] == 0x00020192
    assert result["device_name"] == "EPOS 24/5 (simulated)"
    assert result["op_mode"] == "PROFILED POSITION"
    assert result["state"] == "OPERATION ENABLED"
    assert result["set_point_acknowledged"] and result["target_reached"]
    assert abs(result["position"] - 20000) <= 20


def test_our_master_configures_and_drives_a_python_canopen_local_node(build_dir, python_canopen):
    result = canopen_peer.our_master_drives_local_node(python_canopen)
    report = result["report"]
    assert report["error"] == ""
    assert report["device_type"] == 0x00020192                  # expedited upload
    assert report["device_name"] == "python-canopen local node"  # segmented upload
    assert result["domain"] == b"segmented download from the amb master"
    assert report["tpdo_count"] >= 10                            # TPDO1 on every SYNC, as we mapped it
    assert set(report["statuswords"]) == {0x0237} and set(report["positions"]) == {4242}
    assert len(result["rpdos_received"]) >= 10                   # RPDO1 as we mapped it
    assert all(controlword == 0x000F for controlword, _ in result["rpdos_received"])
    targets = [target for _, target in result["rpdos_received"]]
    assert targets == sorted(targets) and targets[0] > 1000
    assert result["ok"]


def test_a_fault_case_counts_as_safe_only_when_it_ran_and_passed(build_dir, tmp_path):
    # Without the shared capture its test skips: a skipped case proves nothing safe.
    env = dict(os.environ, AMB_SHARED_DATA=str(tmp_path / "absent"))
    cases = {t["name"]: t for t in gtest_cases.gtest_cases("EposCapture.ReadsAll149Frames:EposFaults.FollowingErrorHalts", env)}
    assert cases["ReadsAll149Frames"]["result"] == "SKIPPED"
    assert not gtest_cases.ran_and_passed(cases["ReadsAll149Frames"])
    assert gtest_cases.ran_and_passed(cases["FollowingErrorHalts"])
    failed = dict(cases["FollowingErrorHalts"], failures=[{"failure": "expected halt"}])
    assert not gtest_cases.ran_and_passed(failed)


def test_every_service_beside_sdo_is_decoded_as_python_canopen_reads_it(build_dir, python_canopen, tmp_path):
    from amb_harness.metrics import canopen_services
    log = canopen_services.session_log(tmp_path / "session.log")
    decoded = canopen_capture.decode_with_amb_host(log)
    ours = canopen_services.ours_per_frame(decoded)
    nodes = sorted({f["node"] for f in decoded if f["node"]})
    theirs = canopen_services.python_canopen_per_frame(python_canopen, canopen_services.read_candump(log), nodes,
                                                       canopen_peer.epos_object_dictionary)
    counts, differences = canopen_services.compare_services(ours, theirs)
    assert differences == []
    for service, (alike, frames) in counts.items():
        assert frames > 0, f"the session has no {service} frame"
        assert alike == frames, service
    # A reading that differs is caught: the first PDO called the next PDO number, an EMCY's register changed.
    pdo = next(i for i, r in enumerate(ours) if r and r[0] == "PDO (tx)")
    emcy = next(i for i, r in enumerate(ours) if r and r[0] == "EMCY")
    wrong = list(ours)
    wrong[pdo] = ("PDO (tx)", ours[pdo][1], ours[pdo][2] + 1)
    wrong[emcy] = ("EMCY", ours[emcy][1], (ours[emcy][2][0], ours[emcy][2][1] ^ 1))
    assert [d[0] for d in canopen_services.compare_services(wrong, theirs)[1]] == sorted([pdo, emcy])
