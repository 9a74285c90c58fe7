"""amb bench canopen: the EPOS master cycle (9 nodes, 100 Hz) against python-canopen doing the same cycle.

Ours: `bench_canopen_cycle` (C++) runs EposRobot with nine simulated EPOS nodes and reports the CPU time
of one master cycle (SYNC, nine RPDO1 and the nine TPDOs of the cycle handled), allocations per cycle
and the bus load at 1 Mbit/s from the exact bit count of every frame. The peer: python-canopen's Network
with the same PDO mappings sending SYNC + nine RPDOs and decoding nine TPDOs per cycle over a socketpair.
Both are medians of >= 5 runs after a warm-up.
"""
import json
import socket
import statistics
import subprocess
import time

import can
import canopen  # the peer, pinned in setup/requirements.txt

from amb_harness.runs.canopen_peer import SocketPairBus, epos_object_dictionary
from amb_harness.support.paths import BUILD

DESCRIPTION = "CANopen master cycle, 9 EPOS nodes at 100 Hz: CPU time, bus load, allocations vs python-canopen"


def ours(runs, cycles):
    program = BUILD / "tests" / "cpp" / "firmware_host" / "bench_canopen_cycle"
    result = subprocess.run([str(program), str(runs), str(cycles)], capture_output=True, text=True, check=True)
    return json.loads(result.stdout.strip().splitlines()[-1])


def python_canopen_cycle_us(runs, cycles, nodes=9):
    """CPU time of one python-canopen master cycle: SYNC, RPDO1 to each node, the nodes' TPDO1 decoded."""
    master_end, node_end = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
    bus = SocketPairBus(master_end)
    network = canopen.Network(bus)
    remote = []
    for node_id in range(1, nodes + 1):
        node = canopen.RemoteNode(node_id, epos_object_dictionary(canopen))
        network.add_node(node)
        for maps, entries, cob in ((node.rpdo, (0x6040, 0x607A), 0x200), (node.tpdo, (0x6041, 0x6064), 0x180)):
            pdo = maps[1]
            pdo.clear()
            for index in entries:
                pdo.add_variable(index)
            pdo.cob_id, pdo.enabled, pdo.trans_type = cob + node_id, True, 1
            pdo.subscribe()
        remote.append(node)
    tpdos = [can.Message(arbitration_id=0x180 + n, data=bytes([0x37, 0x06, 1, 2, 3, 4]), is_extended_id=False)
             for n in range(1, nodes + 1)]
    medians = []
    for run in range(-1, runs):
        samples = []
        for cycle in range(cycles):
            start = time.thread_time()
            network.sync.transmit()
            for node in remote:
                node.rpdo[1]["Controlword"].raw = 0x000F
                node.rpdo[1]["Target position"].raw = cycle
                node.rpdo[1].transmit()
            for message in tpdos:
                network.notify(message.arbitration_id, message.data, 0.0)
            samples.append(time.thread_time() - start)
            while True:  # keep the socket drained, outside the timed part
                try:
                    node_end.recv(16, socket.MSG_DONTWAIT)
                except BlockingIOError:
                    break
        if run >= 0:
            medians.append(statistics.median(samples))
    bus.shutdown()
    node_end.close()
    return statistics.median(medians) * 1e6


def measure(options):
    runs, cycles = 7, 500
    mine = ours(runs, cycles)
    peer_us = python_canopen_cycle_us(runs, cycles)
    metrics = {
        "nodes": mine["nodes"],
        "sync_hz": mine["sync_hz"],
        "bus_load_pct": mine["bus_load_pct"],
        "cycle_us": mine["cycle_us"],
        "allocations_per_cycle": mine["allocations_per_cycle"],
        "speedup_vs_python_canopen": peer_us / mine["cycle_us"],
    }
    peers = {"python_canopen": {"cycle_us": peer_us, "version": canopen.__version__, "threads": 1,
                                "settings": "Network over the socketpair bus, 9 RemoteNodes, SYNC + RPDO1 + TPDO1 decoding"}}
    return {"metrics": metrics, "peers": peers}
