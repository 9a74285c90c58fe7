"""python-canopen, the peer CANopen stack, against ours, each driving the other: python-canopen drives a
simulated EPOS that amb-host serves, and amb-host's master drives a python-canopen local node. They meet on a
python-can bus over one end of a socketpair that carries struct can_frame, with the object dictionary of an
EPOS as python-canopen describes it."""
import json
import select
import socket
import struct
import subprocess
import threading
import time

from amb_harness.support.paths import amb_host

CAN_FRAME = struct.Struct("=IB3x8s")  # struct can_frame: id word, length, padding, 8 data bytes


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
