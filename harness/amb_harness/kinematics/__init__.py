"""The arm's kinematics on the harness side (Sec. 4.2.4, 4.3.4): reading the model files the onboard code
writes, running IdentifyKinematics on the simulated robot, the IK test grid, the errors against the
simulator's truth and the figures."""
