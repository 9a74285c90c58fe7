<!--
  A KUKA LBR iiwa 14 R820 standing on the table in front of a fixed Kinect: the third arm that amb eval
  kinematics identifies, seven revolute joints of alternating axes. The joint positions and axes are those of
  KUKA's data sheet of the LBR iiwa 14 R820 and of its published URDFs (iiwa_stack, Drake): joint 1 at
  0.1575 m above the base, joint 2 at 0.36 m, joint 3 at 0.5645 m, joint 4 at 0.78 m (0.42 m above joint 2),
  joint 5 at 0.9645 m, joint 6 at 1.18 m (0.40 m above joint 4), joint 7 at 1.261 m and the flange at
  1.306 m (0.126 m above joint 6). In the zero pose the arm stands straight up with every link frame
  parallel to the base's, and the axes are z, y, z, -y, z, y, z. The links are drawn as cylinders and
  capsules of about the real links' radii (0.07 m at the shoulder to 0.04 m at the flange). Base frame: the
  world's, x forward, y left, z up, origin at BERT's waist height so that the room is the same.

  The base stands at the far end of the table, to the left of the hand as the Kinect sees it, so that the
  start pose holds the hand about 0.75 m in front of the camera with the elbow and the wrist bent: there a
  sweep of +-0.5 rad of any one joint keeps the whole hand inside the image.

  The body "kinect" is the camera frame (x right, y down, z forward) on a tripod, looking 28 degrees down;
  the MuJoCo camera inside it looks along -z with y up, hence its half turn about x. The body "hand" on the
  tool flange (z out of the flange) has no geoms: the simulated world adds the generated hand meshes.
  No geom collides: the joints follow their profiles kinematically.
-->
<mujoco model="iiwa14">
  <compiler angle="radian" boundmass="0.05" boundinertia="1e-5"/>

  <default>
    <geom contype="0" conaffinity="0" material="iiwa_shell"/>
    <joint type="hinge"/>
  </default>

  <asset>
    <material name="iiwa_shell" rgba="0.85 0.86 0.87 1" specular="0.3" shininess="0.4"/>
    <material name="iiwa_ring" rgba="0.95 0.45 0.10 1" specular="0.2"/>
    <material name="iiwa_base" rgba="0.30 0.31 0.33 1" specular="0.2"/>
    <material name="kinect_case" rgba="0.08 0.08 0.09 1" specular="0.5"/>
  </asset>

  <worldbody>
    <body name="tripod" pos="0.0 -0.05 0.78" quat="0.97029573 0 0.24192190 0">
      <geom name="tripod_head" type="box" size="0.03 0.05 0.03" material="kinect_case"/>
      <body name="kinect" pos="0.05 0 0.04" quat="0.5 -0.5 0.5 -0.5">
        <geom name="kinect_case" type="box" pos="0 0 -0.035" size="0.14 0.02 0.03" material="kinect_case"/>
        <camera name="kinect" quat="0 1 0 0" fovy="49.131"/>
      </body>
    </body>

    <body name="iiwa_link_0" pos="1.22 0.18 -0.04" quat="0 0 0 1">
      <geom name="link_0" type="cylinder" fromto="0 0 0 0 0 0.15" size="0.09" material="iiwa_base"/>
      <body name="iiwa_link_1" pos="0 0 0.1575">
        <joint name="iiwa_joint_1" axis="0 0 1"/>
        <geom name="link_1" type="capsule" fromto="0 0 0.03 0 0 0.14" size="0.07"/>
        <geom name="joint_2_housing" type="cylinder" fromto="0 -0.07 0.2025 0 0.07 0.2025" size="0.07"/>
        <body name="iiwa_link_2" pos="0 0 0.2025">
          <joint name="iiwa_joint_2" axis="0 1 0"/>
          <geom name="link_2" type="capsule" fromto="0 0 0.06 0 0 0.15" size="0.065"/>
          <geom name="joint_3_ring" type="cylinder" fromto="0 0 0.185 0 0 0.2045" size="0.066" material="iiwa_ring"/>
          <body name="iiwa_link_3" pos="0 0 0.2045">
            <joint name="iiwa_joint_3" axis="0 0 1"/>
            <geom name="link_3" type="capsule" fromto="0 0 0.03 0 0 0.15" size="0.065"/>
            <geom name="joint_4_housing" type="cylinder" fromto="0 -0.065 0.2155 0 0.065 0.2155" size="0.065"/>
            <body name="iiwa_link_4" pos="0 0 0.2155">
              <joint name="iiwa_joint_4" axis="0 -1 0"/>
              <geom name="link_4" type="capsule" fromto="0 0 0.06 0 0 0.13" size="0.06"/>
              <geom name="joint_5_ring" type="cylinder" fromto="0 0 0.165 0 0 0.1845" size="0.061" material="iiwa_ring"/>
              <body name="iiwa_link_5" pos="0 0 0.1845">
                <joint name="iiwa_joint_5" axis="0 0 1"/>
                <geom name="link_5" type="capsule" fromto="0 0 0.03 0 0 0.15" size="0.06"/>
                <geom name="joint_6_housing" type="cylinder" fromto="0 -0.06 0.2155 0 0.06 0.2155" size="0.06"/>
                <body name="iiwa_link_6" pos="0 0 0.2155">
                  <joint name="iiwa_joint_6" axis="0 1 0"/>
                  <geom name="link_6" type="cylinder" fromto="0 0 0.03 0 0 0.07" size="0.05"/>
                  <body name="iiwa_link_7" pos="0 0 0.081">
                    <joint name="iiwa_joint_7" axis="0 0 1"/>
                    <geom name="flange" type="cylinder" fromto="0 0 0 0 0 0.045" size="0.04" material="iiwa_ring"/>
                    <body name="hand" pos="0 0 0.045"/>
                  </body>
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
         towards the Kinect, about 0.75 m away, the fingers pointing down to the left; every joint at least
         0.7 rad inside its limits, so that each sweeps its full +-0.5 rad, and joint 7 with room for the
         hand model's quarter turns either way. -->
    <key name="start" qpos="-1.701 -0.801 -1.266 1.374 -0.162 -1.372 -1.0"/>
  </keyframe>
</mujoco>
