<!--
  BERT's left arm (../bert/bert.xml) on a vertical linear rail: one slide joint, "shoulder_rail", between
  the torso and the shoulder, so that the kinematic identification meets a prismatic joint. The arm from
  the shoulder to the hand is bert.xml's own, attached from it, and so is the keyframe "start" (bert.xml's
  arm start pose; the rail, which bert.xml lacks, at zero). The torso's geoms are a copy of bert.xml's; the
  head holds the Kinect still where BERT's neck puts it at that start pose (pan 0.42, tilt -0.41 rad), so
  that the camera sees the hand as it sees BERT's. With the rail at zero the arm is BERT's. Joint names and
  order are those of bert_rail.toml.
-->
<mujoco model="bert_rail">
  <compiler angle="radian" boundmass="0.05" boundinertia="1e-5"/>

  <default>
    <geom contype="0" conaffinity="0" material="shell"/>
  </default>

  <asset>
    <model name="bert" file="../bert/bert.xml"/>
  </asset>

  <worldbody>
    <body name="torso">
      <geom name="torso" type="box" pos="-0.03 0 0.22" size="0.11 0.16 0.22"/>
      <geom name="shoulder_bar" type="capsule" fromto="-0.02 -0.19 0.42 -0.02 0.19 0.42" size="0.05"/>
      <geom name="right_shoulder" type="sphere" pos="0 -0.21 0.42" size="0.055" material="joint_cover"/>
      <geom name="right_upper_arm" type="capsule" fromto="0 -0.21 0.39 0 -0.23 0.12" size="0.045"/>
      <geom name="rail" type="box" pos="-0.06 0.19 0.40" size="0.012 0.012 0.26" material="joint_cover"/>

      <body name="neck" pos="0 0 0.50" axisangle="0 0 1 0.42">
        <geom name="neck" type="capsule" fromto="0 0 -0.06 0 0 0.05" size="0.035" material="joint_cover"/>
        <body name="head" pos="0 0 0.07" axisangle="0 -1 0 -0.41">
          <geom name="head_mount" type="box" pos="0 0 0.03" size="0.03 0.05 0.03" material="joint_cover"/>
          <body name="kinect" pos="0.05 0 0.06" quat="0.5 -0.5 0.5 -0.5">
            <geom name="kinect_case" type="box" pos="0 0 -0.035" size="0.14 0.02 0.03" material="kinect_case"/>
            <camera name="kinect" quat="0 1 0 0" fovy="49.131"/>
          </body>
        </body>
      </body>

      <body name="rail_carriage">
        <joint name="shoulder_rail" type="slide" axis="0 0 1"/>
        <geom name="carriage" type="box" pos="-0.06 0.19 0.42" size="0.02 0.025 0.05" material="joint_cover"/>
        <attach model="bert" body="shoulder_pitch" prefix=""/>
      </body>
    </body>
  </worldbody>
</mujoco>
