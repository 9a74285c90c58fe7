<!--
  A Universal Robots UR5 standing on the table in front of a fixed Kinect: the second arm that amb eval
  kinematics identifies (the first is BERT). The joint frames, axes and link lengths are those of the UR5's
  published description (example-robot-data, ur5_joint_limited_robot.urdf: shoulder height 0.089159 m,
  shoulder offset 0.13585 m, upper arm 0.425 m, elbow offset 0.1197 m, forearm 0.39225 m, wrist 1 0.093 m,
  wrist 2 0.09465 m, flange 0.0823 m); the links are drawn as capsules. Base frame: the world's, x forward,
  y left, z up, origin at BERT's waist height so that the room is the same.

  The body "kinect" is the camera frame (x right, y down, z forward) on a tripod, looking 30 degrees down;
  the MuJoCo camera inside it looks along -z with y up, hence its half turn about x. The body "hand" on the
  tool flange (z out of the flange) has no geoms: the simulated world adds the generated hand meshes.
  No geom collides: the joints follow their profiles kinematically.
-->
<mujoco model="ur5">
  <compiler angle="radian" boundmass="0.05" boundinertia="1e-5"/>

  <default>
    <geom contype="0" conaffinity="0" material="ur_shell"/>
    <joint type="hinge"/>
  </default>

  <asset>
    <material name="ur_shell" rgba="0.70 0.74 0.78 1" specular="0.3" shininess="0.4"/>
    <material name="ur_cap" rgba="0.25 0.45 0.65 1" specular="0.2"/>
    <material name="kinect_case" rgba="0.08 0.08 0.09 1" specular="0.5"/>
  </asset>

  <worldbody>
    <body name="tripod" pos="0.0 0.15 0.63" quat="0.96592583 0 0.25881905 0">
      <geom name="tripod_head" type="box" size="0.03 0.05 0.03" material="kinect_case"/>
      <body name="kinect" pos="0.05 0 0.04" quat="0.5 -0.5 0.5 -0.5">
        <geom name="kinect_case" type="box" pos="0 0 -0.035" size="0.14 0.02 0.03" material="kinect_case"/>
        <camera name="kinect" quat="0 1 0 0" fovy="49.131"/>
      </body>
    </body>

    <body name="base_link" pos="1.15 -0.2 -0.04" quat="0 0 0 1">
      <geom name="base" type="cylinder" pos="0 0 0.04" size="0.075 0.04" material="ur_cap"/>
      <body name="shoulder_link" pos="0 0 0.089159">
        <joint name="shoulder_pan_joint" axis="0 0 1"/>
        <geom name="shoulder" type="cylinder" fromto="0 -0.06 0 0 0.14 0" size="0.06" material="ur_cap"/>
        <body name="upper_arm_link" pos="0 0.13585 0" quat="0.70710678 0 0.70710678 0">
          <joint name="shoulder_lift_joint" axis="0 1 0"/>
          <geom name="upper_arm" type="capsule" fromto="0 0 0.05 0 0 0.38" size="0.05"/>
          <body name="forearm_link" pos="0 -0.1197 0.425">
            <joint name="elbow_joint" axis="0 1 0"/>
            <geom name="elbow" type="cylinder" fromto="0 -0.05 0 0 0.13 0" size="0.05" material="ur_cap"/>
            <geom name="forearm" type="capsule" fromto="0 0 0.05 0 0 0.35" size="0.04"/>
            <body name="wrist_1_link" pos="0 0 0.39225" quat="0.70710678 0 0.70710678 0">
              <joint name="wrist_1_joint" axis="0 1 0"/>
              <geom name="wrist_1" type="cylinder" fromto="0 -0.02 0 0 0.12 0" size="0.04" material="ur_cap"/>
              <body name="wrist_2_link" pos="0 0.093 0">
                <joint name="wrist_2_joint" axis="0 0 1"/>
                <geom name="wrist_2" type="cylinder" fromto="0 0 -0.04 0 0 0.09" size="0.04" material="ur_cap"/>
                <body name="wrist_3_link" pos="0 0 0.09465">
                  <joint name="wrist_3_joint" axis="0 1 0"/>
                  <geom name="flange" type="cylinder" fromto="0 0 0 0 0.07 0" size="0.035"/>
                  <body name="hand" pos="0 0.0823 0" quat="0.70710678 -0.70710678 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <!-- The default start pose (true angles, joint order): the hand in view, near the image centre, palm
         towards the Kinect, about 0.65 m away. -->
    <key name="start" qpos="-0.864 -1.012 1.749 2.057 -1.528 2.08"/>
  </keyframe>
</mujoco>
