<!--
  Nico: upper-torso humanoid the size of a 50th-percentile 12-month-old
  (thesis ch. 3; dimensions and their sources in README.md).

  Robot only (Menagerie style); the scenes include this file.
  Conventions
    * World: z up; the robot faces +x; its left is +y. Units SI (m, kg, rad).
    * Every body frame is aligned with the world at qpos = 0, so each joint axis
      below reads directly in world terms at the zero posture.
    * Signs: pitch joints (neck_pitch, head_pitch, eye_tilt) positive = look down;
      pan/waist positive = turn to the robot's left; shoulder_roll positive =
      abduction (arm out sideways) on both sides; shoulder_pitch and elbow_pitch
      positive = flexion (forward/up); the left arm mirrors the right.
    * qpos = 0 is the upright head with both eyes parallel and level: the
      reference posture of thesis Fig. 6.5 ("upright posture to look at its
      caregiver"). The eye frame (site left_eye_focal) is defined there.
    * Limiters: MuJoCo's joint-limit constraint is the physical stop. Each
      joint's calibration limiter is ONE end of its range (joints.csv,
      column limiter_side); the other end is also a hard stop.
  Must load in MuJoCo 2.2.2 (Debian libmujoco) and in current PyPI mujoco:
  no <replicate>, no newer attributes; limited/ctrllimited/forcelimited are set
  explicitly because autolimits defaults to false in 2.2.
-->
<mujoco model="nico">
  <compiler angle="radian"/>

  <!-- Euler integrates joint damping implicitly, so the stiff little servos
       stay stable at 2 ms in both engine versions. -->
  <option timestep="0.002" integrator="Euler"/>

  <visual>
    <!-- 640x480 is the largest camera resolution the thesis uses. -->
    <global offwidth="640" offheight="480"/>
  </visual>

  <default>
    <default class="nico">
      <!-- Collision bits: 1 world/props, 2 robot core (base, torso, shoulders,
           head), 4 distal arm (forearm, wrist, hand, ball), 8 upper arm.
           Core and upper arm never touch each other (they meet at the
           shoulder, which would make spurious contacts), the distal arm can
           bump into the core, and everything hits the world (scene geoms use
           contype 1, conaffinity 15). The two arms never touch each other. -->
      <geom type="capsule" contype="2" conaffinity="4" condim="3" group="1"
            friction="0.8 0.02 0.001" material="shell"/>
      <joint type="hinge" limited="true" solreflimit="0.005 1"/>
      <position ctrllimited="true" forcelimited="true"/>
      <site group="4" rgba="1 1 1 0.5"/>

      <default class="upper_arm">
        <geom contype="8" conaffinity="1"/>
      </default>
      <default class="distal">
        <geom contype="4" conaffinity="0"/>
      </default>
      <!-- Purely visual parts (eyeballs, lenses): no contacts. -->
      <default class="visual">
        <geom contype="0" conaffinity="0"/>
      </default>

      <!-- Joint/actuator classes. kp is sized so gravity sags a joint by
           < 1 deg; damping is near critical for kp and the joint's inertia
           (armature = reflected rotor inertia of the geared motors); forcerange
           is the stall force/torque, so a servo driven into its limiter
           saturates and stalls there instead of pushing without bound. -->
      <default class="waist">
        <joint armature="0.02" damping="2.5"/>
        <position kp="60" forcerange="-6 6"/>
      </default>
      <default class="neck">
        <joint armature="0.005" damping="1.0"/>
        <position kp="40" forcerange="-3 3"/>
      </default>
      <default class="eye">
        <joint armature="0.0005" damping="0.03"/>
        <position kp="0.5" forcerange="-0.15 0.15"/>
      </default>
      <default class="shrug">
        <!-- Worm drive (20:1, non-backdrivable): large reflected mass and
             damping. Lifts shoulders + both arms (~1.2 kg). -->
        <joint type="slide" armature="2" damping="400"/>
        <position kp="20000" forcerange="-60 60"/>
      </default>
      <default class="shoulder">
        <joint armature="0.005" damping="1.0"/>
        <position kp="40" forcerange="-3 3"/>
      </default>
      <default class="elbow">
        <joint armature="0.003" damping="0.5"/>
        <position kp="20" forcerange="-1.5 1.5"/>
      </default>
      <default class="twist">
        <joint armature="0.002" damping="0.3"/>
        <position kp="10" forcerange="-1 1"/>
      </default>
      <default class="wrist">
        <joint armature="0.001" damping="0.12"/>
        <position kp="5" forcerange="-0.5 0.5"/>
      </default>
    </default>
  </default>

  <asset>
    <!-- Unsaturated robot colours so that colour segmentation of the balls
         and objects never fires on the robot itself. -->
    <material name="shell" rgba="0.88 0.88 0.85 1" specular="0.3" shininess="0.3"/>
    <material name="dark" rgba="0.30 0.30 0.32 1"/>
    <material name="eyeball" rgba="0.96 0.96 0.96 1" specular="0.6" shininess="0.8"/>
    <material name="lens" rgba="0.05 0.05 0.06 1" specular="0.8" shininess="0.9"/>
    <!-- Hand balls, saturated and distinct from every scene colour: the right
         (reaching, end-effector) ball is green (hue 120 deg); the left one is
         chartreuse (hue 90 deg, between green and the yellow object) so it can
         never be mistaken for the end effector when it enters the view. -->
    <material name="right_hand_ball" rgba="0 0.9 0 1" specular="0.1"/>
    <material name="left_hand_ball" rgba="0.5 1 0 1" specular="0.1"/>
  </asset>

  <worldbody>
    <!-- Fixed base: a stand whose top (the seat) is 0.70 m above the floor,
         the height of the table in the scenes, at the table's near edge. -->
    <body name="base" pos="0 0 0.70" childclass="nico">
      <!-- The stand is welded to the world, so its mass has no effect. -->
      <geom name="stand" type="box" size="0.05 0.05 0.34" pos="-0.01 0 -0.36" mass="1" material="dark"/>
      <geom name="seat" type="box" size="0.06 0.06 0.01" pos="-0.005 0 -0.01" mass="0.2" material="dark"/>

      <!-- Torso: origin at the seat, on the midline. Waist: 1-DOF about the
             vertical (the real one is a cable drive). -->
      <body name="torso">
        <joint name="waist" class="waist" axis="0 0 1" range="-0.7854 0.7854"/>
        <geom name="belly" type="ellipsoid" size="0.06 0.065 0.11" pos="0 0 0.11" mass="0.8"/>
        <geom name="chest" type="ellipsoid" size="0.055 0.07 0.075" pos="0 0 0.22" mass="0.4"/>

        <!-- Head: neck_pitch -> neck_roll -> neck_pan -> head_pitch, then the
             pan-tilt camera system (eye_tilt carries both eye pans). -->
        <body name="neck_lower" pos="0 0 0.29">
          <joint name="neck_pitch" class="neck" axis="0 1 0" range="-0.7854 0.7854"/>
          <geom name="neck_lower" fromto="0 0 0 0 0 0.012" size="0.022" mass="0.05" material="dark"/>
          <body name="neck_middle" pos="0 0 0.012">
            <joint name="neck_roll" class="neck" axis="1 0 0" range="-0.5236 0.5236"/>
            <geom name="neck_middle" type="sphere" size="0.018" mass="0.03" material="dark"/>
            <body name="neck_upper" pos="0 0 0.012">
              <joint name="neck_pan" class="neck" axis="0 0 1" range="-1.3963 1.3963"/>
              <geom name="neck_upper" fromto="0 0 0 0 0 0.021" size="0.02" mass="0.05" material="dark"/>
              <!-- head_pitch axis 0.335 m above the seat. -->
              <body name="head" pos="0 0 0.021">
                <joint name="head_pitch" class="neck" axis="0 1 0" range="-0.7854 0.7854"/>
                <!-- Cranium: length 0.168, breadth 0.128 (head circumference
                     0.466 m); top 0.47 m above the seat. -->
                <geom name="head" type="ellipsoid" size="0.084 0.064 0.078" pos="0.005 0 0.058" mass="0.5"/>
                <!-- Gyroscope (vestibular signal for neck compensation, §5.1). -->
                <site name="head_imu" pos="0 0 0.05" size="0.006"/>

                <!-- Eye assembly: tilt axis through both eyeball centres,
                     0.387 m above the seat. -->
                <body name="eyes" pos="0.080 0 0.052">
                  <joint name="eye_tilt" class="eye" axis="0 1 0" range="-0.6109 0.6109"/>
                  <geom name="eye_bridge" class="visual" fromto="0 -0.008 0 0 0.008 0" size="0.004" mass="0.01"/>

                  <!-- Baseline 45 mm: interpupillary distance of a one-year-old
                       (README). Each plastic eyeball holds a short-focal
                       (peripheral) and a long-focal (foveal) camera. MuJoCo
                       cameras look along local -Z with +Y up: xyaxes puts image
                       x toward the robot's right and image y up, so at qpos = 0
                       the optical axes are parallel and horizontal (+x). -->
                  <body name="left_eye" pos="0 0.0225 0">
                    <joint name="left_eye_pan" class="eye" axis="0 0 1" range="-0.6981 0.6981"/>
                    <geom name="left_eyeball" class="visual" type="sphere" size="0.012" mass="0.01" material="eyeball"/>
                    <geom name="left_lens_peripheral" class="visual" type="cylinder" size="0.0035 0.0005"
                          pos="0.0118 0 0" zaxis="1 0 0" material="lens"/>
                    <geom name="left_lens_foveal" class="visual" type="cylinder" size="0.0025 0.0005"
                          pos="0.0098 0 0.006" zaxis="1 0 0" material="lens"/>
                    <camera name="left_eye_peripheral" pos="0.0125 0 0" xyaxes="0 -1 0 0 0 1" fovy="65"/>
                    <camera name="left_eye_foveal" pos="0.0105 0 0.006" xyaxes="0 -1 0 0 0 1" fovy="18"/>
                    <!-- Origin of the Fig. 6.5 eye frame: the left peripheral
                         camera's optical centre; X toward the right camera,
                         Y down, Z forward. -->
                    <site name="left_eye_focal" pos="0.0125 0 0" xyaxes="0 -1 0 0 0 -1" size="0.002"/>
                  </body>
                  <body name="right_eye" pos="0 -0.0225 0">
                    <joint name="right_eye_pan" class="eye" axis="0 0 1" range="-0.6981 0.6981"/>
                    <geom name="right_eyeball" class="visual" type="sphere" size="0.012" mass="0.01" material="eyeball"/>
                    <geom name="right_lens_peripheral" class="visual" type="cylinder" size="0.0035 0.0005"
                          pos="0.0118 0 0" zaxis="1 0 0" material="lens"/>
                    <geom name="right_lens_foveal" class="visual" type="cylinder" size="0.0025 0.0005"
                          pos="0.0098 0 0.006" zaxis="1 0 0" material="lens"/>
                    <camera name="right_eye_peripheral" pos="0.0125 0 0" xyaxes="0 -1 0 0 0 1" fovy="65"/>
                    <camera name="right_eye_foveal" pos="0.0105 0 0.006" xyaxes="0 -1 0 0 0 1" fovy="18"/>
                    <site name="right_eye_focal" pos="0.0125 0 0" xyaxes="0 -1 0 0 0 -1" size="0.002"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>

        <!-- Shoulders: ONE slide joint lifts both shoulder pieces (the real
             robot drives both through one worm and two worm gears). Shoulder
             joint centres 0.265 m above the seat, 0.17 m apart. -->
        <body name="shoulders" pos="0 0 0.265">
          <joint name="shoulder_shrug" class="shrug" axis="0 0 1" range="0 0.015"/>
          <geom name="shoulders" fromto="0 -0.07 0 0 0.07 0" size="0.022" mass="0.3"/>

          <!-- Left arm (mirror of the right arm). -->
          <body name="left_shoulder" pos="0 0.085 0">
            <joint name="left_shoulder_roll" class="shoulder" axis="1 0 0" range="-0.2618 1.5708"/>
            <geom name="left_shoulder" type="sphere" size="0.026" mass="0.05" material="dark"/>
            <body name="left_upper_arm">
              <joint name="left_shoulder_pitch" class="shoulder" axis="0 -1 0" range="-0.5236 2.618"/>
              <!-- Upper arm, shoulder to elbow axis 0.105 m. -->
              <geom name="left_upper_arm" class="upper_arm" fromto="0 0 -0.02 0 0 -0.095" size="0.02" mass="0.2"/>
              <body name="left_lower_arm" pos="0 0 -0.105">
                <joint name="left_elbow_pitch" class="elbow" axis="0 -1 0" range="0 2.3562"/>
                <geom name="left_elbow" class="distal" type="sphere" size="0.019" mass="0.02" material="dark"/>
                <body name="left_forearm">
                  <joint name="left_lower_arm_twist" class="twist" axis="0 0 -1" range="-1.5708 1.5708"/>
                  <!-- Forearm, elbow axis to wrist 0.085 m. -->
                  <geom name="left_forearm" class="distal" fromto="0 0 -0.015 0 0 -0.075" size="0.017" mass="0.12"/>
                  <body name="left_wrist" pos="0 0 -0.085">
                    <joint name="left_wrist_roll" class="wrist" axis="1 0 0" range="-0.7854 0.7854"/>
                    <geom name="left_wrist" class="distal" type="sphere" size="0.014" mass="0.03" material="dark"/>
                    <body name="left_hand">
                      <joint name="left_wrist_twist" class="wrist" axis="0 0 -1" range="-1.5708 1.5708"/>
                      <geom name="left_hand" class="distal" type="box" size="0.008 0.016 0.016" pos="0.004 0 -0.028" mass="0.04"/>
                      <!-- phi 19.05 mm ball, 15 mm off the twist axis so the
                           wrist twist moves it too. -->
                      <geom name="left_hand_ball" class="distal" type="sphere" size="0.009525"
                            pos="0.015 0 -0.048" mass="0.0025" material="left_hand_ball"/>
                      <site name="left_hand_ball" pos="0.015 0 -0.048" size="0.003"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>

          <!-- Right arm: the reaching arm, theta1..theta6. -->
          <body name="right_shoulder" pos="0 -0.085 0">
            <joint name="right_shoulder_roll" class="shoulder" axis="-1 0 0" range="-0.2618 1.5708"/>
            <geom name="right_shoulder" type="sphere" size="0.026" mass="0.05" material="dark"/>
            <!-- Centre of the shoulder's two axes: the pointing angle's vertex (evaluation only). -->
            <site name="right_shoulder" pos="0 0 0" size="0.003"/>
            <body name="right_upper_arm">
              <joint name="right_shoulder_pitch" class="shoulder" axis="0 -1 0" range="-0.5236 2.618"/>
              <geom name="right_upper_arm" class="upper_arm" fromto="0 0 -0.02 0 0 -0.095" size="0.02" mass="0.2"/>
              <body name="right_lower_arm" pos="0 0 -0.105">
                <joint name="right_elbow_pitch" class="elbow" axis="0 -1 0" range="0 2.3562"/>
                <geom name="right_elbow" class="distal" type="sphere" size="0.019" mass="0.02" material="dark"/>
                <!-- On the elbow axis: the vertex of adult-like pointing's forearm angle (evaluation only). -->
                <site name="right_elbow" pos="0 0 0" size="0.003"/>
                <body name="right_forearm">
                  <joint name="right_lower_arm_twist" class="twist" axis="0 0 1" range="-1.5708 1.5708"/>
                  <geom name="right_forearm" class="distal" fromto="0 0 -0.015 0 0 -0.075" size="0.017" mass="0.12"/>
                  <body name="right_wrist" pos="0 0 -0.085">
                    <joint name="right_wrist_roll" class="wrist" axis="-1 0 0" range="-0.7854 0.7854"/>
                    <geom name="right_wrist" class="distal" type="sphere" size="0.014" mass="0.03" material="dark"/>
                    <body name="right_hand">
                      <joint name="right_wrist_twist" class="wrist" axis="0 0 1" range="-1.5708 1.5708"/>
                      <geom name="right_hand" class="distal" type="box" size="0.008 0.016 0.016" pos="0.004 0 -0.028" mass="0.04"/>
                      <geom name="right_hand_ball" class="distal" type="sphere" size="0.009525"
                            pos="0.015 0 -0.048" mass="0.0025" material="right_hand_ball"/>
                      <site name="right_hand_ball" pos="0.015 0 -0.048" size="0.003"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- One position servo per joint, named after its joint; ctrlrange = joint
       range. -->
  <actuator>
    <position name="waist" class="waist" joint="waist" ctrlrange="-0.7854 0.7854"/>
    <position name="neck_pitch" class="neck" joint="neck_pitch" ctrlrange="-0.7854 0.7854"/>
    <position name="neck_roll" class="neck" joint="neck_roll" ctrlrange="-0.5236 0.5236"/>
    <position name="neck_pan" class="neck" joint="neck_pan" ctrlrange="-1.3963 1.3963"/>
    <position name="head_pitch" class="neck" joint="head_pitch" ctrlrange="-0.7854 0.7854"/>
    <position name="eye_tilt" class="eye" joint="eye_tilt" ctrlrange="-0.6109 0.6109"/>
    <position name="left_eye_pan" class="eye" joint="left_eye_pan" ctrlrange="-0.6981 0.6981"/>
    <position name="right_eye_pan" class="eye" joint="right_eye_pan" ctrlrange="-0.6981 0.6981"/>
    <position name="shoulder_shrug" class="shrug" joint="shoulder_shrug" ctrlrange="0 0.015"/>
    <position name="left_shoulder_roll" class="shoulder" joint="left_shoulder_roll" ctrlrange="-0.2618 1.5708"/>
    <position name="left_shoulder_pitch" class="shoulder" joint="left_shoulder_pitch" ctrlrange="-0.5236 2.618"/>
    <position name="left_elbow_pitch" class="elbow" joint="left_elbow_pitch" ctrlrange="0 2.3562"/>
    <position name="left_lower_arm_twist" class="twist" joint="left_lower_arm_twist" ctrlrange="-1.5708 1.5708"/>
    <position name="left_wrist_roll" class="wrist" joint="left_wrist_roll" ctrlrange="-0.7854 0.7854"/>
    <position name="left_wrist_twist" class="wrist" joint="left_wrist_twist" ctrlrange="-1.5708 1.5708"/>
    <position name="right_shoulder_roll" class="shoulder" joint="right_shoulder_roll" ctrlrange="-0.2618 1.5708"/>
    <position name="right_shoulder_pitch" class="shoulder" joint="right_shoulder_pitch" ctrlrange="-0.5236 2.618"/>
    <position name="right_elbow_pitch" class="elbow" joint="right_elbow_pitch" ctrlrange="0 2.3562"/>
    <position name="right_lower_arm_twist" class="twist" joint="right_lower_arm_twist" ctrlrange="-1.5708 1.5708"/>
    <position name="right_wrist_roll" class="wrist" joint="right_wrist_roll" ctrlrange="-0.7854 0.7854"/>
    <position name="right_wrist_twist" class="wrist" joint="right_wrist_twist" ctrlrange="-1.5708 1.5708"/>
  </actuator>

  <sensor>
    <gyro name="head_gyro" site="head_imu"/>
    <jointpos name="waist_pos" joint="waist"/>
    <jointpos name="neck_pitch_pos" joint="neck_pitch"/>
    <jointpos name="neck_roll_pos" joint="neck_roll"/>
    <jointpos name="neck_pan_pos" joint="neck_pan"/>
    <jointpos name="head_pitch_pos" joint="head_pitch"/>
    <jointpos name="eye_tilt_pos" joint="eye_tilt"/>
    <jointpos name="left_eye_pan_pos" joint="left_eye_pan"/>
    <jointpos name="right_eye_pan_pos" joint="right_eye_pan"/>
    <jointpos name="shoulder_shrug_pos" joint="shoulder_shrug"/>
    <jointpos name="left_shoulder_roll_pos" joint="left_shoulder_roll"/>
    <jointpos name="left_shoulder_pitch_pos" joint="left_shoulder_pitch"/>
    <jointpos name="left_elbow_pitch_pos" joint="left_elbow_pitch"/>
    <jointpos name="left_lower_arm_twist_pos" joint="left_lower_arm_twist"/>
    <jointpos name="left_wrist_roll_pos" joint="left_wrist_roll"/>
    <jointpos name="left_wrist_twist_pos" joint="left_wrist_twist"/>
    <jointpos name="right_shoulder_roll_pos" joint="right_shoulder_roll"/>
    <jointpos name="right_shoulder_pitch_pos" joint="right_shoulder_pitch"/>
    <jointpos name="right_elbow_pitch_pos" joint="right_elbow_pitch"/>
    <jointpos name="right_lower_arm_twist_pos" joint="right_lower_arm_twist"/>
    <jointpos name="right_wrist_roll_pos" joint="right_wrist_roll"/>
    <jointpos name="right_wrist_twist_pos" joint="right_wrist_twist"/>
  </sensor>

  <!-- qpos/ctrl order: waist, neck_pitch, neck_roll, neck_pan, head_pitch,
       eye_tilt, left_eye_pan, right_eye_pan, shoulder_shrug, left arm (6),
       right arm (6). -->
  <keyframe>
    <!-- home: head upright, eyes parallel and level (this is where the
         Fig. 6.5 eye frame is defined), shrug mid-range, both arms bent in
         front of the body. -->
    <key name="home"
         qpos="0 0 0 0 0 0 0 0 0.0075 0.2 0.9 1.2 0 0 0 0.2 0.9 1.2 0 0 0"
         ctrl="0 0 0 0 0 0 0 0 0.0075 0.2 0.9 1.2 0 0 0 0.2 0.9 1.2 0 0 0"/>
    <!-- babble: head turned right and pitched down (neck_pitch 0.25,
         neck_pan -0.55, head_pitch 0.1, eye_tilt 0.5; eyes still parallel) so
         both peripheral cameras look at the right arm's workspace: about 35 %
         of uniformly random right-arm postures put the ball in both views.
         Right hand in front, ~0.18 m from the eyes; left arm hanging out of
         view. -->
    <key name="babble"
         qpos="0 0.25 0 -0.55 0.1 0.5 0 0 0.0075 0.1 0 0.3 0 0 0 0.4 0.9 0.6 0 0 0"
         ctrl="0 0.25 0 -0.55 0.1 0.5 0 0 0.0075 0.1 0 0.3 0 0 0 0.4 0.9 0.6 0 0 0"/>
    <!-- look_table: head and eyes pitched down (0.2 + 0.2 + 0.25 rad) so both
         peripheral cameras see all six joint-attention objects; left arm
         hanging, right arm as in home. -->
    <key name="look_table"
         qpos="0 0.2 0 0 0.2 0.25 0 0 0.0075 0.1 0 0.3 0 0 0 0.2 0.9 1.2 0 0 0"
         ctrl="0 0.2 0 0 0.2 0.25 0 0 0.0075 0.1 0 0.3 0 0 0 0.2 0.9 1.2 0 0 0"/>
  </keyframe>
</mujoco>
