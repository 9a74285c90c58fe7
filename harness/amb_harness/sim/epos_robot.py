"""The simulated robot through the EPOS path (Sec. 3.2.1): a behaviour drives EposRobot, the C++ CANopen
master, which drives one simulated EPOS per joint over a socketpair; the nodes' motors are the SimWorld's
joints, and the world's clock follows the bus's simulated time.

Why the world's joints are the motors, rather than the drives' own profiles pushing the world along: the
world already holds the one model of how the joints move (sim/joint_profiles.py: exact EPOS-like
profiles, the position loop's lag, the hidden power-on offsets, the end stops), which the camera, the
ground truth and the direct SimRobot use. The simulated EPOS adds the bus in front of it (object
dictionary, SDO, PDOs on SYNC, the CiA 402 state machine and set-point handshake, heartbeats, EMCY), so a
behaviour sees the same motion through either robot, later by the bus's latency, and no two models can
drift apart.

Time moves only inside the EPOS robot's calls: the simulated network steps time, the nodes ask
WorldJoints for the joints at each step, and that moves the world on. EposSimCamera therefore waits for
its next frame with run_until, serving the bus meanwhile, as a program on the real robot must.
"""
from amb_harness.sim.robot import SimCamera
from amb_harness.support.core import amb_core


class WorldJoints:
    """The joint model of firmware_host/devices/epos/joint_model_motors.hpp over a SimWorld.

    positions_at(time) moves the world on to time and gives the encoder angles there; move(joint, target,
    speed) takes effect at the time of the last positions_at, together with every other move given then,
    as one command of the world (a joint not moved keeps its target and speed, so its profile goes on)."""

    def __init__(self, world):
        self.world = world
        self._targets = world.measured_positions()
        self._speeds = [joint.max_speed_rad_s for joint in world.description.joints]
        self._moved = False

    def positions_at(self, time_s):
        if time_s > self.world.time_s:
            if self._moved:
                self.world.command(self._targets, self._speeds)
                self._moved = False
            self.world.advance(time_s - self.world.time_s)
        return self.world.measured_positions().tolist()

    def move(self, joint, target_rad, speed_rad_s):
        self._targets[joint] = target_rad
        self._speeds[joint] = speed_rad_s
        self._moved = True


def start_epos_robot(world):
    """An amb_core.SimulatedEposRobot whose nodes drive world's joints, started (every node configured by
    SDO and enabled); the world's clock has moved on by the start-up's simulated time."""
    robot = amb_core.SimulatedEposRobot(str(world.description.path), WorldJoints(world))
    robot.start()
    return robot


class EposSimCamera(SimCamera):
    """The world's Kinect for a behaviour over the EPOS robot: waiting for a frame serves the bus, and a
    halted robot fails the grab."""

    def __init__(self, world, robot, depth=True):
        super().__init__(world, depth)
        self.robot = robot

    def grab(self):
        # As amb-host's ServedCamera: a robot that has halted fails the wait for frames with its reason.
        if self.robot.halted:
            raise RuntimeError(f"the robot halted: {self.robot.halt_reason}")
        self.robot.run_until(self.robot.now_s() + 1.0 / self.camera.rate_hz)
        self.last = self.world.capture(depth=self.depth)
        return self.last.rgb, self.last.depth_mm, self.last.time_s, self.last.index
