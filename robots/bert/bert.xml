<!--
  BERT-like upper torso (thesis Fig. 3.1): a fixed torso, a 2-DOF neck carrying a Kinect and a 7-DOF left
  arm of human proportions (3 shoulder joints, the elbow, a spherical wrist whose 3 axes meet at the wrist
  centre). Base frame: x forward, y left, z up, origin at the waist. Joint names and order are those of
  bert.toml, which holds the limits, speeds and encoders; zero angles are the pose below (arm hanging
  straight down, palm towards the body, head looking straight ahead).

  The body "kinect" is the camera frame (x right, y down, z forward); the MuJoCo camera inside it looks
  along -z with y up, hence its half turn about x. Its field of view is set from bert.toml's fy when the
  simulated world loads the model.

  The body "hand" has no geoms here: the simulated world adds the generated triangle meshes of the palm
  and the long thin fingers (amb_harness/sim/hand_mesh.py), which are also the ground-truth hand mesh.
  Its frame: origin at the wrist centre, z towards the fingertips, y out of the palm, x towards the thumb.

  No geom collides: the simulated joints follow their profiles kinematically.
-->
<mujoco model="bert">
  <!-- Minimum masses only satisfy the compiler: the joints are driven kinematically. -->
  <compiler angle="radian" boundmass="0.05" boundinertia="1e-5"/>

  <default>
    <geom contype="0" conaffinity="0" material="shell"/>
    <joint type="hinge"/>
  </default>

  <asset>
    <material name="shell" rgba="0.82 0.83 0.85 1" specular="0.3" shininess="0.4"/>
    <material name="joint_cover" rgba="0.22 0.23 0.25 1" specular="0.2"/>
    <material name="kinect_case" rgba="0.08 0.08 0.09 1" specular="0.5"/>
  </asset>

  <worldbody>
    <body name="torso">
      <geom name="torso" type="box" pos="-0.03 0 0.22" size="0.11 0.16 0.22"/>
      <geom name="shoulder_bar" type="capsule" fromto="-0.02 -0.19 0.42 -0.02 0.19 0.42" size="0.05"/>
      <geom name="right_shoulder" type="sphere" pos="0 -0.21 0.42" size="0.055" material="joint_cover"/>
      <geom name="right_upper_arm" type="capsule" fromto="0 -0.21 0.39 0 -0.23 0.12" size="0.045"/>

      <body name="neck" pos="0 0 0.50">
        <joint name="neck_pan" axis="0 0 1"/>
        <geom name="neck" type="capsule" fromto="0 0 -0.06 0 0 0.05" size="0.035" material="joint_cover"/>

        <body name="head" pos="0 0 0.07">
          <joint name="neck_tilt" axis="0 -1 0"/>
          <geom name="head_mount" type="box" pos="0 0 0.03" size="0.03 0.05 0.03" material="joint_cover"/>

          <body name="kinect" pos="0.05 0 0.06" quat="0.5 -0.5 0.5 -0.5">
            <geom name="kinect_case" type="box" pos="0 0 -0.035" size="0.14 0.02 0.03" material="kinect_case"/>
            <camera name="kinect" quat="0 1 0 0" fovy="49.131"/>
          </body>
        </body>
      </body>

      <body name="shoulder_pitch" pos="0 0.21 0.42">
        <joint name="shoulder_flexion" axis="0 -1 0"/>
        <geom name="left_shoulder" type="sphere" size="0.055" material="joint_cover"/>

        <body name="shoulder_roll">
          <joint name="shoulder_abduction" axis="1 0 0"/>

          <body name="upper_arm">
            <joint name="shoulder_rotation" axis="0 0 -1"/>
            <geom name="upper_arm" type="capsule" fromto="0 0 -0.04 0 0 -0.28" size="0.043"/>

            <body name="forearm" pos="0 0 -0.32">
              <joint name="elbow_flexion" axis="0 -1 0"/>
              <geom name="elbow" type="sphere" size="0.042" material="joint_cover"/>
              <geom name="forearm" type="capsule" fromto="0 0 -0.03 0 0 -0.23" size="0.034"/>

              <body name="wrist_rotator" pos="0 0 -0.28">
                <joint name="wrist_pronation" axis="0 0 1"/>
                <geom name="wrist" type="capsule" fromto="0 0 0.05 0 0 0.012" size="0.022" material="joint_cover"/>

                <body name="wrist_pitch">
                  <joint name="wrist_flexion" axis="-1 0 0"/>

                  <body name="hand" quat="0 1 0 0">
                    <joint name="wrist_deviation" axis="0 1 0"/>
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
    <!-- The default start pose (true angles, in the order of the joints above): the hand in view, roughly
         centred, palm towards the Kinect, fingers up, about 0.7 m away. -->
    <key name="start" qpos="0.42 -0.41 0.89 0.14 -0.15 0.91 0 0.34 0.04"/>
  </keyframe>
</mujoco>
