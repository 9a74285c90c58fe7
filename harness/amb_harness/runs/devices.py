"""The simulated robot served as devices to amb-host run in its own process (hardware in the loop).

amb-host sees only devices: the EPOS drives on a CAN socketpair (amb_core.SimulatedDrives, whose motors are
the world's joints, sim/epos_robot.py's WorldJoints) and the Kinect as a live device of the project's OpenNI2
driver (a Unix socket it connects to, firmware_host/devices/openni2/live_protocol.hpp). The chain that runs is the
onboard program's own. Two clocks:
- lock-step (the default): the host's clock is the world's (firmware_host/can/lockstep_clock.hpp); its every
  wait is a request that moves the world, the drives and the camera on, so the run is the same however
  slowly the machine renders;
- real time: the host runs on its monotonic clock, as on the robot, and the world follows the wall clock,
  the drives stepped to the time elapsed and a frame rendered every camera period. This holds only where
  the machine renders and steps faster than real time; where it does not, the drives answer late and the
  host's watchdogs halt the robot with the reason, as they would on a robot whose bus is overloaded.

The camera's frames are noted with the robot's readings at each, for scoring as runs/chain.py does.
"""
import json
import os
import select
import signal
import socket
import struct
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from amb_harness.runs.chain import ChainRun
from amb_harness.sim.epos_robot import WorldJoints
from amb_harness.sim.hand_scenes import make_scene
from amb_harness.support.core import amb_core
from amb_harness.support.paths import WITH_FIXTURE_DRIVER, amb_host, fixture_driver
from amb_harness.support.robot_description import exploratory_limits, load_robot_description

SILENT_HOST_S = 120.0   # real seconds without a clock request from a live host: it has hung


def devices_available():
    """None when amb-host can run against the simulated devices here, else why not."""
    for path in (amb_host(), fixture_driver(), WITH_FIXTURE_DRIVER):
        if not path.exists():
            return f"{path} is missing (the build has no OpenNI2?)"
    return None


class LimitWatchingJoints(WorldJoints):
    """The world's joints as the drives' motors, counting every move a drive was asked to make outside its
    joint's exploratory limits (within one encoder count): what got past the host's safety layer."""

    def __init__(self, world):
        super().__init__(world)
        self.limits = [exploratory_limits(j) for j in world.description.joints]
        self.counts = [j.encoder_count_rad for j in world.description.joints]
        self.outside = 0

    def move(self, joint, target_rad, speed_rad_s):
        lower, upper = self.limits[joint]
        if not lower - self.counts[joint] <= target_rad <= upper + self.counts[joint]:
            self.outside += 1
        super().move(joint, target_rad, speed_rad_s)


class DeviceServer:
    """The world's drives, camera and clock, served to one amb-host process."""

    def __init__(self, world, robot_file, scratch, can_interface=None):
        """can_interface: a SocketCAN interface (vcan0) both ends open; None: a socketpair."""
        self.world = world
        self.period_s = 1.0 / world.description.camera.rate_hz
        self.clock_host, self.clock = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        self.joints = LimitWatchingJoints(world)
        self.can_interface = can_interface
        if can_interface is None:
            self.can_host, can_drives = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
            self.drives = amb_core.SimulatedDrives(str(robot_file), self.joints, can_drives.detach())
        else:
            self.can_host = None
            self.drives = amb_core.SimulatedDrives.on_interface(str(robot_file), self.joints, can_interface)
        self.camera_path = Path(scratch) / "kinect.sock"
        self.listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.listener.bind(str(self.camera_path))
        self.listener.listen(1)
        self.camera = None
        self.frames_sent = 0
        self.next_frame_s = None
        self.noted = []            # (time, joint readings) of every frame sent
        self.on_frame = None       # called with the server after each frame sent (a test's fault)

    def host_arguments(self, real_time=False):
        clock = [] if real_time else ["--lockstep", f"fd:{self.clock_host.fileno()}"]
        can = self.can_interface or f"fd:{self.can_host.fileno()}"
        return ["--can", can, *clock, "--camera", f"amb-live:{self.camera_path}"]

    def pass_fds(self):
        return tuple(s.fileno() for s in (self.can_host, self.clock_host) if s is not None)

    def _close_host_ends(self):
        for s in (self.can_host, self.clock_host):
            if s is not None:
                s.close()

    def serve_in_real_time(self, process):
        """Steps the drives and renders the camera with the wall clock until the host exits."""
        self._close_host_ends()
        started = time.monotonic()
        while process.poll() is None:
            if self.camera is None and select.select([self.listener], [], [], 0)[0]:
                self._connect_camera()
            self._advance(time.monotonic() - started)

    def serve(self, process):
        """Answers the host's clock and renders its camera until it exits."""
        self._close_host_ends()
        heard = time.monotonic()
        while True:
            waiting = [self.clock] + ([self.listener] if self.camera is None else [])
            readable, _, _ = select.select(waiting, [], [], 1.0)
            if not readable:
                if process.poll() is not None:
                    return
                if time.monotonic() - heard > SILENT_HOST_S:
                    raise TimeoutError(f"amb-host asked for no time in {SILENT_HOST_S} s")
                continue
            if self.listener in readable:
                self._connect_camera()
            if self.clock in readable:
                request = self.clock.recv(16)
                if len(request) != 8:  # the host has gone (closed), or is not speaking the protocol
                    return
                heard = time.monotonic()
                self._advance(struct.unpack("<d", request)[0])
                self.clock.send(struct.pack("<dQ", self.drives.now_s, self.frames_sent))

    def close(self):
        for s in (self.clock, self.listener, self.camera):
            if s is not None:
                s.close()

    def _connect_camera(self):
        self.camera, _ = self.listener.accept()
        c = self.world.description.camera
        self.camera.sendall(b"AMBLIVE1" + struct.pack("<ii5d", c.width, c.height, c.fx, c.fy, c.cx, c.cy, c.rate_hz))
        self.next_frame_s = self.drives.now_s + self.period_s

    def _advance(self, until_s):
        """Towards until_s, rendering the frames due on the way, until a drive writes to the host."""
        while True:
            target = until_s if self.camera is None else min(until_s, self.next_frame_s)
            wrote = self.drives.advance_until(target)
            now = self.drives.now_s
            if self.camera is not None and now >= self.next_frame_s - 1e-9:
                self._send_frame(now)
                self.next_frame_s += self.period_s
            if wrote or now >= until_s:
                return

    def _send_frame(self, now):
        if self.world.time_s < now:
            self.world.advance(now - self.world.time_s)
        frame = self.world.capture()
        self.frames_sent += 1
        header = b"FRAM" + struct.pack("<IQ", self.frames_sent, round(now * 1e6))
        try:
            self.camera.sendall(header + frame.depth_mm.tobytes() + frame.rgb.tobytes())
        except OSError:  # the host closed its camera
            self.camera.close()
            self.camera = None
            return
        self.noted.append((now, self.world.measured_positions()))
        if self.on_frame is not None:
            self.on_frame(self)


@dataclass
class DevicesRun(ChainRun):
    """A ChainRun of amb-host's, with its exit code, its standard error and the drives' states at its end;
    refused_commands counts the moves that reached a drive outside the exploratory limits."""
    returncode: int = 0
    stderr: str = ""
    drive_states: list = field(default_factory=list)


def chain_result(folder, layers, returncode):
    """amb_core.run_chain's result, read from the folder's run.jsonl that amb-host wrote."""
    path = Path(folder) / "run.jsonl"
    records = [json.loads(line) for line in path.read_text().splitlines()] if path.exists() else []
    failed = next((r for r in records if r["status"] != "ok"), None)
    wanted = list(layers) or ["find_hand", "centre", "hand_model", "kinematics"]
    ok = returncode == 0 and failed is None and all(any(r["layer"] == l for r in records) for l in wanted)
    return {"ok": ok, "failed_layer": failed["layer"] if failed else "", "reason": failed["reason"] if failed else "",
            "records": records}


def run_chain_on_devices(robot_file, seed, distractors, folder, layers=(), settings=(), resume=False, score=None,
                         on_frame=None, real_time=False, can_interface=None, realism="ideal"):
    """amb-host run, its own process, on the world of seed served as devices (runs/chain.run_chain's world);
    settings: --set TABLE.KEY=VALUE strings; on_frame(server, host process) after every frame sent, for a
    test's faults; score(run, world, server) as runs/chain's; real_time: the world follows the wall clock
    rather than the host's lock-step requests; can_interface: the drives and the host on a SocketCAN interface
    (vcan0) rather than a socketpair; realism: the world's level (support/realism.py)."""
    description = load_robot_description(robot_file)
    scene = make_scene(description, seed, distractors, realism)
    with tempfile.TemporaryDirectory() as scratch, \
            scene.world(description) as world:
        server = DeviceServer(world, description.path, scratch, can_interface)
        command = [str(WITH_FIXTURE_DRIVER), str(fixture_driver()), str(amb_host()), "run", "--robot", str(description.path), "--out",
                   str(folder), *server.host_arguments(real_time)]
        if layers:
            command += ["--layers", ",".join(layers)]
        if resume:
            command.append("--resume")
        for setting in settings:
            command += ["--set", setting]
        reads_before = world.truth_reads
        started = time.perf_counter()
        with open(Path(scratch) / "stderr", "w+") as stderr:
            process = subprocess.Popen(command, pass_fds=server.pass_fds(), stdout=subprocess.DEVNULL, stderr=stderr)
            if on_frame is not None:
                server.on_frame = lambda s: on_frame(s, process)
            try:
                (server.serve_in_real_time if real_time else server.serve)(process)
                returncode = process.wait(timeout=60)
            finally:
                if process.poll() is None:
                    process.kill()
                server.close()
            stderr.seek(0)
            output = stderr.read()
        run = DevicesRun(str(description.path), seed, distractors, Path(folder),
                         chain_result(folder, layers, returncode), world.truth_reads - reads_before, server.joints.outside,
                         time.perf_counter() - started, returncode=returncode, stderr=output,
                         drive_states=server.drives.drive_states())
        if score is not None:
            score(run, world, server)
    return run


def host_process(wrapper):
    """The amb-host process that with_fixture_driver.sh runs (its child), to signal it."""
    children = Path(f"/proc/{wrapper.pid}/task/{wrapper.pid}/children").read_text().split()
    return int(children[0]) if children else wrapper.pid


def terminate_host(wrapper):
    os.kill(host_process(wrapper), signal.SIGTERM)
