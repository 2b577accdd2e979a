<!--
  Preschooler: a one-armed upper-torso robot with a four-year-old's proportions, the second body Nico's
  development runs on (robot.toml beside this file says which part plays which role). It differs from
  Nico on purpose: other joint names, no trunk joint, a two-joint neck, fixed eyes with a wider baseline
  and wider lenses, a longer arm whose rotation sits in the upper arm, and a flexion/deviation wrist in
  place of Nico's twist-roll-twist. Dimensions and their sources: README.md.

  Conventions as Nico's (models/nico/nico.xml): world z up, the robot faces +x, its left is +y, SI units,
  every body frame aligned with the world at qpos = 0; pitch-like joints positive look or bend down/forward;
  abduction positive moves the arm out sideways. The eye frame is the left camera's at qpos = 0 (the head
  upright, looking straight ahead). Loads in MuJoCo 2.2.2 and PyPI mujoco (no newer attributes).
-->
<mujoco model="preschooler">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="Euler"/>

  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>

  <default>
    <default class="preschooler">
      <!-- Collision bits as Nico's: 1 world, 2 core, 4 distal arm, 8 upper arm. -->
      <geom type="capsule" contype="2" conaffinity="4" condim="3" group="1" friction="0.8 0.02 0.001"
            material="shell"/>
      <joint type="hinge" limited="true" solreflimit="0.005 1"/>
      <position ctrllimited="true" forcelimited="true"/>
      <site group="4" rgba="1 1 1 0.5"/>
      <default class="upper_arm">
        <geom contype="8" conaffinity="1"/>
      </default>
      <default class="distal">
        <geom contype="4" conaffinity="0"/>
      </default>
      <default class="visual">
        <geom contype="0" conaffinity="0"/>
      </default>
      <!-- kp sags no joint by more than about half a degree under gravity; damping is near critical for kp
           and the joint's inertia; forcerange is the stall torque. -->
      <default class="neck">
        <joint armature="0.01" damping="2.0"/>
        <position kp="80" forcerange="-5 5"/>
      </default>
      <default class="shoulder">
        <joint armature="0.01" damping="3.0"/>
        <position kp="120" forcerange="-6 6"/>
      </default>
      <default class="rotation">
        <joint armature="0.004" damping="1.0"/>
        <position kp="40" forcerange="-2 2"/>
      </default>
      <default class="elbow">
        <joint armature="0.004" damping="1.0"/>
        <position kp="40" forcerange="-2.5 2.5"/>
      </default>
      <default class="wrist">
        <joint armature="0.002" damping="0.3"/>
        <position kp="10" forcerange="-0.8 0.8"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="shell" rgba="0.80 0.83 0.88 1" specular="0.3" shininess="0.3"/>
    <material name="dark" rgba="0.28 0.29 0.32 1"/>
    <material name="lens" rgba="0.05 0.05 0.06 1" specular="0.8" shininess="0.9"/>
    <!-- The end-effector ball: Nico's saturated green, the colour the vision defaults look for. -->
    <material name="hand_ball" rgba="0 0.9 0 1" specular="0.1"/>
  </asset>

  <worldbody>
    <body name="base" pos="0 0 0.70" childclass="preschooler">
      <geom name="stand" type="box" size="0.06 0.06 0.34" pos="-0.02 0 -0.36" mass="1" material="dark"/>
      <geom name="belly" type="ellipsoid" size="0.075 0.085 0.15" pos="-0.01 0 0.15" mass="1.4"/>
      <geom name="chest" type="ellipsoid" size="0.07 0.10 0.10" pos="-0.01 0 0.30" mass="0.8"/>
      <geom name="shoulder_bar" type="capsule" fromto="0 0.11 0.36 0 -0.11 0.36" size="0.03" mass="0.2"/>

      <!-- Two-joint neck: yaw, then nod; the head carries the gyro and both cameras. -->
      <body name="neck" pos="0 0 0.40">
        <joint name="head_yaw" class="neck" axis="0 0 1" range="-1.2217 1.2217"/>
        <geom name="neck" fromto="0 0 0 0 0 0.03" size="0.025" mass="0.1" material="dark"/>
        <body name="skull" pos="0 0 0.03">
          <joint name="head_nod" class="neck" axis="0 1 0" range="-0.5236 0.9599"/>
          <geom name="skull" type="ellipsoid" size="0.092 0.073 0.095" pos="0.01 0 0.075" mass="0.9"/>
          <site name="imu" pos="0 0 0.06" size="0.006"/>
          <geom name="left_lens" class="visual" type="cylinder" size="0.005 0.002" pos="0.101 0.026 0.075"
                zaxis="1 0 0" material="lens"/>
          <geom name="right_lens" class="visual" type="cylinder" size="0.005 0.002" pos="0.101 -0.026 0.075"
                zaxis="1 0 0" material="lens"/>
          <camera name="cam_left" pos="0.104 0.026 0.075" xyaxes="0 -1 0 0 0 1" fovy="70"/>
          <camera name="cam_right" pos="0.104 -0.026 0.075" xyaxes="0 -1 0 0 0 1" fovy="70"/>
        </body>
      </body>

      <!-- The right arm: shoulder abduction, flexion, upper-arm rotation, elbow, then a two-axis wrist. -->
      <body name="upper_arm_root" pos="0 -0.13 0.36">
        <joint name="arm_abduct" class="shoulder" axis="-1 0 0" range="-0.2618 1.5708"/>
        <site name="shoulder" pos="0 0 0" size="0.004"/>
        <geom name="shoulder_cap" class="upper_arm" type="sphere" size="0.03" mass="0.05" material="dark"/>
        <body name="upper_arm_flexed">
          <joint name="arm_flex" class="shoulder" axis="0 -1 0" range="-0.5236 2.618"/>
          <inertial pos="0 0 -0.01" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
          <body name="upper_arm">
            <joint name="arm_rotate" class="rotation" axis="0 0 1" range="-1.2217 1.2217"/>
            <geom name="upper_arm" class="upper_arm" fromto="0 0 -0.025 0 0 -0.130" size="0.026" mass="0.35"/>
            <body name="forearm" pos="0 0 -0.150">
              <joint name="elbow_flex" class="elbow" axis="0 -1 0" range="0 2.4435"/>
              <site name="elbow" pos="0 0 0" size="0.004"/>
              <geom name="elbow" class="distal" type="sphere" size="0.024" mass="0.03" material="dark"/>
              <geom name="forearm" class="distal" fromto="0 0 -0.02 0 0 -0.115" size="0.022" mass="0.2"/>
              <body name="wrist" pos="0 0 -0.128">
                <joint name="wrist_flex" class="wrist" axis="0 -1 0" range="-1.0472 1.0472"/>
                <geom name="wrist" class="distal" type="sphere" size="0.017" mass="0.03" material="dark"/>
                <body name="hand">
                  <joint name="wrist_deviate" class="wrist" axis="1 0 0" range="-0.5236 0.5236"/>
                  <geom name="palm" class="distal" type="box" size="0.012 0.022 0.03" pos="0.006 0 -0.04" mass="0.06"/>
                  <geom name="hand_ball" class="distal" type="sphere" size="0.009525" pos="0.02 0 -0.06"
                        material="hand_ball" mass="0.01"/>
                  <site name="hand_ball" pos="0.02 0 -0.06" size="0.003"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="head_yaw" class="neck" joint="head_yaw" ctrlrange="-1.2217 1.2217"/>
    <position name="head_nod" class="neck" joint="head_nod" ctrlrange="-0.5236 0.9599"/>
    <position name="arm_abduct" class="shoulder" joint="arm_abduct" ctrlrange="-0.2618 1.5708"/>
    <position name="arm_flex" class="shoulder" joint="arm_flex" ctrlrange="-0.5236 2.618"/>
    <position name="arm_rotate" class="rotation" joint="arm_rotate" ctrlrange="-1.2217 1.2217"/>
    <position name="elbow_flex" class="elbow" joint="elbow_flex" ctrlrange="0 2.4435"/>
    <position name="wrist_flex" class="wrist" joint="wrist_flex" ctrlrange="-1.0472 1.0472"/>
    <position name="wrist_deviate" class="wrist" joint="wrist_deviate" ctrlrange="-0.5236 0.5236"/>
  </actuator>

  <sensor>
    <gyro name="head_rate" site="imu"/>
  </sensor>

  <!-- qpos/ctrl order: head_yaw, head_nod, arm_abduct, arm_flex, arm_rotate, elbow_flex, wrist_flex,
       wrist_deviate. -->
  <keyframe>
    <!-- upright: the head level (the eye frame), the arm bent in front. -->
    <key name="upright" qpos="0 0 0.2 0.9 0 1.2 0 0" ctrl="0 0 0.2 0.9 0 1.2 0 0"/>
    <!-- watch_hand: the head turned right and down at the arm's workspace, the hand in front. -->
    <key name="watch_hand" qpos="-0.6 0.65 0.3 0.9 0 0.7 0 0" ctrl="-0.6 0.65 0.3 0.9 0 0.7 0 0"/>
  </keyframe>
</mujoco>
