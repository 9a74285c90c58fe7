"""Our decoding of the CANopen services beside SDO (NMT, SYNC, EMCY, heartbeat and boot-up, PDOs) against
python-canopen's, frame by frame, over a session of our master with the simulated EPOS nodes (every frame
of it, both ways: tests/cpp/firmware_host/canopen_session_log.cpp). The real capture holds SDO frames only;
Wireshark checks those (evals/canopen.py).

python-canopen reads each frame as its own objects do when a Network is fed it (Network.notify): a
RemoteNode for every node of the session, whose NMT master takes the heartbeats and boot-ups (the state
byte) and the NMT commands (the state they command), whose EMCY consumer takes its emergencies (code and
register), and whose PDO maps, set to CiA 301's predefined connection set, take the PDOs (which map);
SYNC is the frame on the network's SYNC COB-ID. The states an NMT command leaves are compared with CiA 301's
table of commands, written here, not python-canopen's.
"""
import re
import subprocess

from amb_harness.support.paths import BUILD

SESSION_PROGRAM = BUILD / "tests" / "cpp" / "firmware_host" / "canopen_session_log"
# CiA 301's NMT commands: command specifier -> the state the addressed nodes enter (a reset: initialisation,
# whose boot-up message then says pre-operational).
NMT_COMMAND_STATES = {0x01: "OPERATIONAL", 0x02: "STOPPED", 0x80: "PRE-OPERATIONAL", 0x81: "INITIALISING",
                      0x82: "INITIALISING"}
SERVICES = ("NMT", "SYNC", "EMCY", "heartbeat", "boot-up", "PDO (tx)", "PDO (rx)")


def session_log(path):
    """Writes the session's candump log to path (the C++ program); returns path."""
    subprocess.run([str(SESSION_PROGRAM), str(path)], check=True, capture_output=True, text=True)
    return path


def read_candump(path):
    """(can_id, data bytes) of every frame of a candump log."""
    frames = []
    for line in open(path):
        match = re.match(r"\(\d+\.\d+\) \S+ ([0-9A-F]+)#([0-9A-F]*)$", line.strip())
        if match:
            frames.append((int(match.group(1), 16), bytes.fromhex(match.group(2))))
    return frames


def ours_per_frame(decoded):
    """(service, node, detail) of each frame as `amb-host can decode` read it (None: SDO and the rest)."""
    readings = []
    for frame in decoded:
        kind, node, text = frame["type"], frame["node"], frame["description"]
        if kind == "NMT":
            command, target = re.search(r"command 0x([0-9A-F]+) to node (\d+)", text).groups()
            readings.append(("NMT", int(target), int(command, 16)))
        elif kind == "SYNC":
            readings.append(("SYNC", 0, None))
        elif kind == "EMCY":
            code, register = re.search(r"0x([0-9A-F]{4}) .*register 0x([0-9A-F]{2})", text).groups()
            readings.append(("EMCY", node, (int(code, 16), int(register, 16))))
        elif kind == "NMT Error Control":
            readings.append(("heartbeat", node, text.split(": ", 1)[1].upper()))
        elif kind == "NMT Error Control (boot-up)":
            readings.append(("boot-up", node, None))
        elif match := re.fullmatch(r"PDO(\d) \((tx|rx)\)", kind):
            readings.append((f"PDO ({match.group(2)})", node, int(match.group(1))))
        else:
            readings.append(None)
    return readings


def python_canopen_per_frame(canopen, frames, nodes, object_dictionary):
    """(service, node, detail) of each frame as python-canopen's objects read it (None: not one of ours);
    object_dictionary(canopen): a node's dictionary with the four PDOs each way."""
    network = canopen.Network()
    remote = {}
    seen = []   # what the callbacks of the current frame saw
    for node_id in nodes:
        node = canopen.RemoteNode(node_id, object_dictionary(canopen))
        network.add_node(node)
        node.nmt.add_heartbeat_callback(
            lambda state, n=node_id: seen.append(("boot-up", n, None) if state == 0 else
                                                 ("heartbeat", n, canopen.nmt.NMT_STATES.get(state, str(state)))))
        node.emcy.add_callback(lambda entry, n=node_id: seen.append(("EMCY", n, (entry.code, entry.register))))
        for maps, direction in ((node.tpdo, "tx"), (node.rpdo, "rx")):
            for number in range(1, 5):
                pdo = maps.map[number]
                pdo.cob_id = pdo.predefined_cob_id   # python-canopen's own predefined connection set
                pdo.enabled = True
                pdo.subscribe()
                pdo.add_callback(lambda _, n=node_id, d=direction, k=number: seen.append((f"PDO ({d})", n, k)))
        remote[node_id] = node
    readings = []
    for can_id, data in frames:
        seen.clear()
        network.notify(can_id, data, 0.0)
        if can_id == network.sync.cob_id:
            seen.append(("SYNC", 0, None))
        elif can_id == 0 and len(data) == 2:
            # The states python-canopen's NMT masters are in after the command, read back per node.
            target = data[1]
            states = {remote[n].nmt.state for n in remote if target in (0, n)}
            seen.append(("NMT", target, states))
        readings.append(seen[0] if len(seen) == 1 else None)
    return readings


def compare_services(ours, theirs):
    """{service: [frames read alike, frames]} over the frames either reads as one of SERVICES, and the
    frames read differently (index, ours, theirs). An NMT command is read alike when python-canopen's
    addressed nodes are all in the state CiA 301 says our command leaves them in."""
    counts = {service: [0, 0] for service in SERVICES}
    differences = []
    for index, (mine, other) in enumerate(zip(ours, theirs)):
        if mine is None and other is None:
            continue
        service = (mine or other)[0]
        counts[service][1] += 1
        if mine is not None and other is not None and mine[:2] == other[:2] and (
                other[2] == {NMT_COMMAND_STATES.get(mine[2])} if service == "NMT" else mine[2] == other[2]):
            counts[service][0] += 1
        else:
            differences.append((index, mine, other))
    return counts, differences
