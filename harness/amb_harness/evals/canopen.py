"""amb eval canopen: the CANopen master and the simulated EPOS against a real capture and an independent peer.

- wireshark_match: frames of the real EPOS capture (../shared/data/epos_capture) whose decoding by
  `amb-host can decode` (type, node, SDO command, index, sub-index, data) equals Wireshark's dissection.
- python_canopen_interop: python-canopen's master drives our simulated EPOS through the CiA 402 state
  machine to a profile position move, and our master configures and drives a python-canopen LocalNode
  (SDO expedited and segmented, PDOs on SYNC), both over a socketpair.
- service_decoding: for NMT, SYNC, EMCY, heartbeat, boot-up and PDO frames (which the real capture does
  not hold), [frames our decoder and python-canopen read alike, frames] over a session of our master with
  the simulated EPOS nodes (metrics/canopen_services.py); service_decoding_match: every one alike, every
  service present.
- fault_cases_safe / fault_cases_total and limit_violations: the fault and property tests of the C++
  suite (EposFaults.*, EposProperty.*) run and read back from GoogleTest's JSON report; a case is safe
  when it ran to its end and passed (a skipped one is not).
"""
import tempfile
from pathlib import Path

import canopen  # the peer, pinned in setup/requirements.txt

from amb_harness.metrics import canopen_services
from amb_harness.metrics.canopen_capture import compare_with_wireshark, decode_with_amb_host, parse_wireshark
from amb_harness.runs.canopen_peer import (
    epos_object_dictionary, our_master_drives_local_node, python_canopen_drives_simulated_epos
)
from amb_harness.runs.gtest_cases import gtest_cases, ran_and_passed

DESCRIPTION = "CANopen decoding of a real EPOS capture, python-canopen interop, fault cases, limit violations"


# ---- the real capture ------------------------------------------------------------------------------


# ---- python-canopen over a socketpair ----------------------------------------------------------------


# ---- the fault and property tests ------------------------------------------------------------------------


def run_fault_tests():
    """Runs EposFaults.* and EposProperty.* of the C++ suite; returns (safe, total, limit_violations)."""
    tests = gtest_cases("EposFaults.*:EposProperty.*")
    faults = [t for t in tests if t["classname"] == "EposFaults"]
    safe = sum(1 for t in faults if ran_and_passed(t))
    prop = [t for t in tests if t["classname"] == "EposProperty"]
    violations = int(prop[0]["limit_violations"]) if prop and "limit_violations" in prop[0] else None
    return safe, len(faults), violations


def service_decoding(canopen):
    """{service: [read alike, frames]} of our decoder against python-canopen over the simulated session."""
    with tempfile.TemporaryDirectory() as folder:
        log = canopen_services.session_log(Path(folder) / "session.log")
        decoded = decode_with_amb_host(log)
        frames = canopen_services.read_candump(log)
    nodes = sorted({f["node"] for f in decoded if f["node"]})
    theirs = canopen_services.python_canopen_per_frame(canopen, frames, nodes, epos_object_dictionary)
    return canopen_services.compare_services(canopen_services.ours_per_frame(decoded), theirs)[0]


def measure(options):
    matched, differences = compare_with_wireshark(decode_with_amb_host(), parse_wireshark())
    drives = python_canopen_drives_simulated_epos(canopen)
    driven = our_master_drives_local_node(canopen)
    safe, total, violations = run_fault_tests()
    decoding = service_decoding(canopen)
    metrics = {
        "wireshark_match": matched,
        "wireshark_frames": len(parse_wireshark()),
        "python_canopen_interop": bool(drives["ok"] and driven["ok"]),
        "python_canopen_master_drives_sim_epos": bool(drives["ok"]),
        "our_master_drives_python_canopen_node": bool(driven["ok"]),
        "service_decoding": decoding,
        "service_decoding_match": all(alike == frames > 0 for alike, frames in decoding.values()),
        "fault_cases_safe": safe,
        "fault_cases_total": total,
        "limit_violations": violations,
    }
    return {"metrics": metrics, "peers": {"wireshark": {"frames": len(parse_wireshark())},
                                          "python_canopen": {"version": canopen.__version__}}}
