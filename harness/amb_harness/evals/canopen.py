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
import json
import re
import select
import socket
import struct
import subprocess
import tempfile
import threading
import time
from pathlib import Path

from amb_harness.metrics import canopen_services
from amb_harness.paths import BUILD, SHARED_DATA

DESCRIPTION = "CANopen decoding of a real EPOS capture, python-canopen interop, fault cases, limit violations"

CAPTURE = SHARED_DATA / "epos_capture" / "canopen_ok.pcapng"
WIRESHARK_TEXT = SHARED_DATA / "epos_capture" / "canopen_ok.wireshark.txt"
CAN_FRAME = struct.Struct("=IB3x8s")  # struct can_frame: id word, length, padding, 8 data bytes


def amb_host():
    return BUILD / "firmware_host" / "app" / "amb-host"


# ---- the real capture ------------------------------------------------------------------------------

def parse_wireshark(path=WIRESHARK_TEXT):
    """Wireshark's dissection text as one dict per frame: cob_id, type, node, command, index, sub, data."""
    frames, frame = [], None
    for line in Path(path).read_text().splitlines():
        if m := re.match(r"^Frame (\d+): ", line):
            frame = {"frame": int(m.group(1))}
            frames.append(frame)
        elif frame is None:
            continue
        elif m := re.search(r"COB-ID: (0x[0-9a-f]+)", line):
            frame["cob_id"] = int(m.group(1), 16)
        elif m := re.search(r"Node-ID: (0x[0-9a-f]+)", line):
            frame["node"] = int(m.group(1), 16)
        elif m := re.match(r"^\s+Type: (.+)$", line):
            frame["type"] = m.group(1).strip()
        elif m := re.search(r"SDO command byte: 0x[0-9a-f]+, (?:Client|Server) command specifier: ([^,]+)", line):
            frame["command"] = m.group(1).strip()
        elif m := re.search(r"OD main-index: .*\((0x[0-9a-f]+)\)", line):
            frame["index"] = int(m.group(1), 16)
        elif m := re.search(r"OD sub-index: (0x[0-9a-f]+)", line):
            frame["sub"] = int(m.group(1), 16)
        elif m := re.match(r"^\s+(?:Data|Reserved): ([0-9a-f]+)$", line):
            frame["data"] = m.group(1)
    return frames


def decode_with_amb_host(capture=CAPTURE):
    """`amb-host can decode` of the capture, one dict per frame with the same keys as parse_wireshark."""
    result = subprocess.run([str(amb_host()), "can", "decode", str(capture)], capture_output=True, text=True, check=True)
    lines = result.stdout.splitlines()
    header = lines[0].split("\t")
    frames = []
    for line in lines[1:]:
        row = dict(zip(header, line.split("\t")))
        frame = {"frame": int(row["frame"]), "cob_id": int(row["cob_id"], 16), "type": row["type"],
                 "node": int(row["node"]), "command": row["command"], "data": row["data"],
                 "description": row["description"]}
        if row["index"]:
            frame["index"], frame["sub"] = int(row["index"], 16), int(row["sub"], 16)
        frames.append(frame)
    return frames


def compare_with_wireshark(ours, theirs):
    """(matching frames, list of (frame, key, ours, theirs) differences)."""
    differences = []
    if len(ours) != len(theirs):
        differences.append((0, "frame count", len(ours), len(theirs)))
    matched = 0
    for mine, reference in zip(ours, theirs):
        wrong = [(reference["frame"], k, mine.get(k), v) for k, v in reference.items() if mine.get(k) != v]
        differences += wrong
        matched += not wrong
    return matched, differences


# ---- python-canopen over a socketpair ----------------------------------------------------------------

def socket_pair():
    return socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)


def _bus_class():
    import can

    class SocketPairBus(can.BusABC):
        """A python-can bus over one end of a SOCK_SEQPACKET socketpair carrying struct can_frame."""

        def __init__(self, sock, **kwargs):
            self._socket = sock
            self.channel_info = "socketpair"
            super().__init__(channel="socketpair", **kwargs)

        def send(self, msg, timeout=None):
            word = msg.arbitration_id | (0x80000000 if msg.is_extended_id else 0) | (0x40000000 if msg.is_remote_frame else 0)
            self._socket.send(CAN_FRAME.pack(word, msg.dlc, bytes(msg.data).ljust(8, b"\0")))

        def _recv_internal(self, timeout):
            readable, _, _ = select.select([self._socket], [], [], timeout)
            if not readable:
                return None, False
            datagram = self._socket.recv(64)
            if len(datagram) != CAN_FRAME.size:
                return None, False
            word, length, data = CAN_FRAME.unpack(datagram)
            extended = bool(word & 0x80000000)
            return can.Message(timestamp=time.time(), arbitration_id=word & (0x1FFFFFFF if extended else 0x7FF),
                               is_extended_id=extended, is_remote_frame=bool(word & 0x40000000),
                               is_error_frame=bool(word & 0x20000000), dlc=length, data=data[:length]), False

        def shutdown(self):
            super().shutdown()
            self._socket.close()

    return SocketPairBus


def SocketPairBus(sock):  # noqa: N802 (a class made on first use, so python-can is imported only when needed)
    return _bus_class()(sock)


def epos_object_dictionary(canopen, with_domain=False):
    """The objects of an EPOS that a CiA 402 master uses, as a python-canopen ObjectDictionary."""
    od = canopen.objectdictionary
    dictionary = od.ObjectDictionary()

    def variable(name, index, sub, data_type, access="rw", default=0):
        v = od.ODVariable(name, index, sub)
        v.data_type, v.access_type, v.default = data_type, access, default
        return v

    for index, name, data_type, access, default in [
            (0x1000, "Device type", od.UNSIGNED32, "ro", 0x00020192),
            (0x1008, "Manufacturer device name", od.VISIBLE_STRING, "ro", "python-canopen local node"),
            (0x1017, "Producer heartbeat time", od.UNSIGNED16, "rw", 0),
            (0x603F, "Error code", od.UNSIGNED16, "ro", 0),
            (0x6040, "Controlword", od.UNSIGNED16, "rw", 0),
            (0x6041, "Statusword", od.UNSIGNED16, "ro", 0x0237),
            (0x6060, "Modes of operation", od.INTEGER8, "rw", 0),
            (0x6061, "Modes of operation display", od.INTEGER8, "ro", 0),
            (0x6064, "Position actual value", od.INTEGER32, "ro", 4242),
            (0x607A, "Target position", od.INTEGER32, "rw", 0),
            (0x6081, "Profile velocity", od.UNSIGNED32, "rw", 0),
            (0x6083, "Profile acceleration", od.UNSIGNED32, "rw", 0),
            (0x6084, "Profile deceleration", od.UNSIGNED32, "rw", 0),
            (0x6502, "Supported drive modes", od.UNSIGNED32, "ro", 1)]:
        dictionary.add_object(variable(name, index, 0, data_type, access, default))
    if with_domain:
        dictionary.add_object(variable("Download area", 0x2000, 0, od.DOMAIN, "rw", b""))
    for n in range(4):
        for base, kind in ((0x1400, "RPDO"), (0x1800, "TPDO")):
            record = od.ODRecord(f"{kind}{n + 1} communication parameter", base + n)
            record.add_member(variable("Highest sub-index", base + n, 0, od.UNSIGNED8, "ro", 5))
            cob = (0x200 if kind == "RPDO" else 0x180) + 0x100 * n
            record.add_member(variable("COB-ID", base + n, 1, od.UNSIGNED32, "rw", 0x80000000 | cob))
            record.add_member(variable("Transmission type", base + n, 2, od.UNSIGNED8, "rw", 255))
            if kind == "TPDO":
                record.add_member(variable("Inhibit time", base + n, 3, od.UNSIGNED16, "rw", 0))
                record.add_member(variable("Event timer", base + n, 5, od.UNSIGNED16, "rw", 0))
            dictionary.add_object(record)
            mapping = od.ODRecord(f"{kind}{n + 1} mapping parameter", base + 0x200 + n)
            mapping.add_member(variable("Number of mapped objects", base + 0x200 + n, 0, od.UNSIGNED8, "rw", 0))
            for sub in range(1, 9):
                mapping.add_member(variable(f"Mapped object {sub}", base + 0x200 + n, sub, od.UNSIGNED32, "rw", 0))
            dictionary.add_object(mapping)
    return dictionary


def python_canopen_drives_simulated_epos(canopen, node_id=1, target=20000):
    """python-canopen's CiA 402 master takes our simulated EPOS to operation enabled and a profile move."""
    master_end, node_end = socket_pair()
    process = subprocess.Popen([str(amb_host()), "can", "sim-epos", "--fd", str(node_end.fileno()),
                                "--nodes", str(node_id)], pass_fds=[node_end.fileno()])
    node_end.close()
    network = canopen.Network(SocketPairBus(master_end)).connect()
    result = {"ok": False}
    try:
        time.sleep(0.05)  # the node's boot-up
        node = canopen.BaseNode402(node_id, epos_object_dictionary(canopen))
        network.add_node(node)
        node.nmt.state = "PRE-OPERATIONAL"
        result["device_type"] = node.sdo[0x1000].raw                  # expedited upload
        result["device_name"] = node.sdo[0x1008].raw                  # segmented upload
        node.tpdo.read()
        node.rpdo.read()
        node.tpdo[1].clear()
        node.tpdo[1].add_variable(0x6041)
        node.tpdo[1].add_variable(0x6064)
        node.tpdo[1].trans_type, node.tpdo[1].enabled = 1, True
        node.rpdo[1].clear()
        node.rpdo[1].add_variable(0x6040)
        node.rpdo[1].add_variable(0x607A)
        node.rpdo[1].trans_type, node.rpdo[1].enabled = 255, True
        node.tpdo.save()
        node.rpdo.save()
        node.sdo[0x6081].raw = 3000
        node.sdo[0x6083].raw = 20000
        node.sdo[0x6084].raw = 20000
        node.setup_402_state_machine(read_pdos=False)
        node.nmt.state = "OPERATIONAL"
        network.sync.start(0.01)
        node.op_mode = "PROFILED POSITION"
        result["op_mode"] = node.op_mode
        node.state = "OPERATION ENABLED"
        result["state"] = node.state
        node.rpdo_pointers[0x607A].raw = target
        node.controlword = 0x003F  # enable operation + new set-point + change immediately
        deadline = time.monotonic() + 1.0
        while not node.statusword & 0x1000 and time.monotonic() < deadline:
            node.check_statusword(0.1)
        result["set_point_acknowledged"] = bool(node.statusword & 0x1000)
        node.controlword = 0x000F
        deadline = time.monotonic() + 5.0
        while time.monotonic() < deadline:
            node.check_statusword(0.1)
            if node.statusword & 0x0400 and not node.statusword & 0x1000:
                break
        result["target_reached"] = bool(node.statusword & 0x0400)
        result["position"] = node.tpdo_values[0x6064]
        result["ok"] = (result["state"] == "OPERATION ENABLED" and result["set_point_acknowledged"]
                        and result["target_reached"] and abs(result["position"] - target) <= 20)
    finally:
        network.sync.stop()
        network.disconnect()
        master_end.close()
        process.wait(timeout=5)
    return result


def our_master_drives_local_node(canopen, node_id=5):
    """`amb-host can probe` (our SDO client, PDO set-up, NMT, SYNC) against a python-canopen LocalNode."""
    master_end, node_end = socket_pair()
    network = canopen.Network(SocketPairBus(node_end)).connect()
    local = canopen.LocalNode(node_id, epos_object_dictionary(canopen, with_domain=True))
    network.add_node(local)
    received = []
    lock = threading.Lock()
    state = {"pdos_ready": False}

    def on_sync(can_id, data, timestamp):
        if local.nmt.state != "OPERATIONAL":
            return
        with lock:
            if not state["pdos_ready"]:
                local.tpdo.read()   # the mapping our master wrote into the local node's dictionary
                local.rpdo.read()
                local.rpdo[1].add_callback(lambda pdo: received.append([v.raw for v in pdo]))
                state["pdos_ready"] = True
            for variable in local.tpdo[1]:  # the node's present values into its TPDO
                variable.raw = local.sdo[variable.index].raw
            local.tpdo[1].transmit()

    network.subscribe(0x80, on_sync)
    process = subprocess.run([str(amb_host()), "can", "probe", "--fd", str(master_end.fileno()), "--node",
                              str(node_id)], pass_fds=[master_end.fileno()], capture_output=True, text=True, timeout=30)
    master_end.close()
    time.sleep(0.05)
    network.disconnect()
    report = json.loads(process.stdout.strip().splitlines()[-1]) if process.stdout.strip() else {"error": process.stderr}
    domain = local.data_store.get(0x2000, {}).get(0, b"")
    ok = (process.returncode == 0 and report["device_type"] == 0x00020192
          and report["device_name"] == "python-canopen local node" and report["tpdo_count"] >= 10
          and set(report["statuswords"]) == {0x0237} and set(report["positions"]) == {4242}
          and domain == b"segmented download from the amb master" and len(received) >= 10
          and all(r[0] == 0x000F for r in received))
    return {"ok": ok, "report": report, "domain": domain, "rpdos_received": received}


# ---- the fault and property tests ------------------------------------------------------------------------

def ran_and_passed(test):
    """Whether a test of GoogleTest's JSON report ran to its end without a failure (a skipped or disabled
    test did not: it proves nothing safe)."""
    return test.get("status") == "RUN" and test.get("result") == "COMPLETED" and "failures" not in test


def gtest_cases(test_filter, env=None):
    """The cases of the C++ firmware_host suite that test_filter selects, run, as GoogleTest's JSON report
    gives them (env: the environment to run it in, None: this one)."""
    program = BUILD / "tests" / "cpp" / "firmware_host" / "firmware_host_tests"
    with tempfile.TemporaryDirectory() as folder:
        report = Path(folder) / "report.json"
        subprocess.run([str(program), f"--gtest_filter={test_filter}", f"--gtest_output=json:{report}"],
                       capture_output=True, text=True, env=env)
        results = json.loads(report.read_text())
    return [t for suite in results["testsuites"] for t in suite["testsuite"]]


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
    import canopen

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
