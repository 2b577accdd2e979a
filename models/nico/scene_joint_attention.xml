<!--
  Joint-attention scene (thesis ch. 6, Fig. 6.2-6.5): Nico at the near edge of
  a table, six coloured objects on the table and a caregiver sitting across it.

  Object positions are SPEC §7 / thesis §6.2 coordinates, (X, Z) in mm in the
  eye frame of Fig. 6.5 (site left_eye_focal at the "home" keyframe: origin at
  the left peripheral camera's optical centre, X toward the right camera,
  Y down, Z forward), converted to world coordinates:
      world = (0.0925 + Z, 0.0225 - X, 1.087 - Y)     [m]
  The table top is at z = 0.70 m, i.e. Y = +0.387 m in the eye frame; each
  object is a 35 mm cube resting on it, so its centre is at Y = 0.3695 m
  (z = 0.7175 m). All objects, the caregiver head and the target are mocap
  bodies, so experiments can move them; none of them collides with anything.

  Caregiver: mocap body caregiver_head, facing along its local +x axis. In the
  default pose it looks straight at the robot: facing direction [0, 0, -1] in
  the eye frame (world -x), the reference head pose of thesis §6.2. Its eyes are
  level with the robot's eyes (Y = 0) and centred between them (X = 22.5 mm),
  1.10 m away (head centre at Z = 1.10 m).
  Its blue irises and the orange and red discs on the nose tip and the mouth
  are the facial features the robot's head-pose estimator finds by colour
  (python/nico/skills/attention/head_pose.py reads their positions and colours from here).
-->
<mujoco model="nico_scene_joint_attention">
  <include file="nico.xml"/>

  <statistic center="0.55 0 0.95" extent="1.2"/>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <global azimuth="145" elevation="-25"/>
  </visual>

  <default>
    <default class="world">
      <geom contype="1" conaffinity="15" condim="3" group="0"/>
    </default>
    <!-- Props (objects, caregiver): visual only. -->
    <default class="prop">
      <geom contype="0" conaffinity="0" group="0"/>
    </default>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.86 0.87 0.89" rgb2="0.62 0.63 0.66"
             width="256" height="256"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.55 0.55 0.56" rgb2="0.45 0.45 0.46"
             width="256" height="256"/>
    <material name="floor" texture="floor" texrepeat="6 6" reflectance="0.05"/>
    <material name="table" rgba="0.62 0.55 0.48 1" specular="0.1"/>
    <material name="table_leg" rgba="0.40 0.37 0.34 1"/>
    <!-- Six distinct saturated object colours, hues >= 35 deg apart and away
         from the hand balls (green 120 deg, chartreuse 90 deg) and the target
         (red-orange 15 deg): the presets of cpp/nico/vision/colour.cpp. -->
    <material name="obj_yellow" rgba="1 1 0 1"/>
    <material name="obj_aquamarine" rgba="0 1 0.75 1"/>
    <material name="obj_azure" rgba="0 0.5 1 1"/>
    <material name="obj_violet" rgba="0.25 0 1 1"/>
    <material name="obj_magenta" rgba="1 0 1 1"/>
    <material name="obj_rose" rgba="1 0 0.4 1"/>
    <!-- Caregiver: skin, hair, eyes, clothes. -->
    <material name="skin" rgba="0.91 0.74 0.62 1" specular="0.15" shininess="0.3"/>
    <material name="skin_dark" rgba="0.84 0.62 0.52 1"/>
    <material name="lips" rgba="0.70 0.36 0.36 1"/>
    <material name="hair" rgba="0.22 0.15 0.10 1"/>
    <material name="sclera" rgba="0.97 0.97 0.97 1" specular="0.5" shininess="0.8"/>
    <!-- Facial features the robot's head-pose estimator finds by colour (python/nico/skills/attention/head_pose.py):
         saturated hues in the gaps between the object and ball presets (blue 232, orange 37 and red
         356 deg; presets at 15, 60, 90, 120, 165, 210, 255, 300, 336 deg). The red mouth marker sits in
         the lips so its edge pixels blend toward the lips' hue (0 deg), not into a preset. -->
    <material name="iris" rgba="0.08 0.2 0.95 1" specular="0.6" shininess="0.9"/>
    <material name="nose_tip" rgba="1 0.62 0 1" specular="0.2"/>
    <material name="mouth_mark" rgba="1 0 0.067 1" specular="0.2"/>
    <material name="shirt" rgba="0.38 0.42 0.48 1"/>
    <material name="chair" rgba="0.30 0.28 0.26 1"/>
  </asset>

  <worldbody>
    <!-- A third-person view for videos and stills (nico.robot.video), never the robot's: from the robot's right: the robot, the objects on the table and the caregiver. -->
    <camera name="observer" pos="0.62 -1.75 1.5" xyaxes="1 0 0 0 0.3482 0.9374" fovy="45"/>
    <light name="key" pos="0.6 0.8 2.5" dir="-0.2 -0.3 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2"/>
    <light name="fill" pos="0.2 -1 2" dir="0.4 0.5 -1" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false"/>
    <geom name="floor" class="world" type="plane" size="0 0 0.05" material="floor"/>

    <!-- Table: top at 0.70 m (the robot's seat height), 0.90 x 1.20 m. -->
    <body name="table">
      <geom name="table_top" class="world" type="box" size="0.45 0.6 0.02" pos="0.52 0 0.68" material="table"/>
      <geom name="table_leg1" class="world" type="box" size="0.025 0.025 0.33" pos="0.12 0.55 0.33" material="table_leg"/>
      <geom name="table_leg2" class="world" type="box" size="0.025 0.025 0.33" pos="0.12 -0.55 0.33" material="table_leg"/>
      <geom name="table_leg3" class="world" type="box" size="0.025 0.025 0.33" pos="0.92 0.55 0.33" material="table_leg"/>
      <geom name="table_leg4" class="world" type="box" size="0.025 0.025 0.33" pos="0.92 -0.55 0.33" material="table_leg"/>
    </body>

    <!-- The six objects (35 mm cubes); eye-frame (X, Z) in mm in the comment. -->
    <body name="obj_LL" mocap="true" pos="0.7325 -0.3015 0.7175">  <!-- [ 324, 640] -->
      <geom name="obj_LL" class="prop" type="box" size="0.0175 0.0175 0.0175" material="obj_yellow"/>
    </body>
    <body name="obj_M" mocap="true" pos="0.7325 -0.0315 0.7175">   <!-- [  54, 640] -->
      <geom name="obj_M" class="prop" type="box" size="0.0175 0.0175 0.0175" material="obj_aquamarine"/>
    </body>
    <body name="obj_RR" mocap="true" pos="0.7325 0.2585 0.7175">   <!-- [-236, 640] -->
      <geom name="obj_RR" class="prop" type="box" size="0.0175 0.0175 0.0175" material="obj_azure"/>
    </body>
    <body name="obj_L" mocap="true" pos="0.5525 -0.1715 0.7175">   <!-- [ 194, 460] -->
      <geom name="obj_L" class="prop" type="box" size="0.0175 0.0175 0.0175" material="obj_violet"/>
    </body>
    <body name="obj_R" mocap="true" pos="0.5525 0.1485 0.7175">    <!-- [-126, 460] -->
      <geom name="obj_R" class="prop" type="box" size="0.0175 0.0175 0.0175" material="obj_magenta"/>
    </body>
    <body name="obj_B" mocap="true" pos="0.3725 -0.0315 0.7175">   <!-- [  54, 280] -->
      <geom name="obj_B" class="prop" type="box" size="0.0175 0.0175 0.0175" material="obj_rose"/>
    </body>

    <!-- Caregiver's body (static) and chair, behind the far table edge. -->
    <body name="caregiver_body">
      <geom name="caregiver_torso" class="prop" type="box" size="0.11 0.21 0.19" pos="1.27 0 0.74" material="shirt"/>
      <geom name="caregiver_shoulders" class="prop" type="capsule" fromto="1.25 -0.19 0.9 1.25 0.19 0.9" size="0.06" material="shirt"/>
      <geom name="caregiver_neck" class="prop" type="capsule" fromto="1.21 0 0.93 1.2 0 0.99" size="0.045" material="skin"/>
      <geom name="chair_seat" class="prop" type="box" size="0.22 0.24 0.03" pos="1.32 0 0.45" material="chair"/>
      <geom name="chair_back" class="prop" type="box" size="0.03 0.24 0.3" pos="1.52 0 0.78" material="chair"/>
      <geom name="chair_leg" class="prop" type="box" size="0.2 0.2 0.21" pos="1.32 0 0.21" material="chair"/>
    </body>

    <!-- Caregiver's head: local +x = facing direction (nose), +y = the
         caregiver's left, +z = up. quat = 180 deg about z: faces the robot. -->
    <body name="caregiver_head" mocap="true" pos="1.1925 0 1.067" quat="0 0 0 1">
      <geom name="caregiver_face" class="prop" type="ellipsoid" size="0.10 0.078 0.115" material="skin"/>
      <geom name="caregiver_hair" class="prop" type="ellipsoid" size="0.10 0.083 0.095" pos="-0.02 0 0.045" material="hair"/>
      <geom name="caregiver_left_ear" class="prop" type="ellipsoid" size="0.012 0.01 0.028" pos="-0.005 0.078 0.005" material="skin_dark"/>
      <geom name="caregiver_right_ear" class="prop" type="ellipsoid" size="0.012 0.01 0.028" pos="-0.005 -0.078 0.005" material="skin_dark"/>
      <!-- Eyes: white sclera with a thin blue iris disc in front of it, clear of the sclera everywhere so
           its whole outline shows from any view the caregiver takes (its image centroid is its centre). -->
      <geom name="caregiver_left_sclera" class="prop" type="sphere" size="0.012" pos="0.084 0.032 0.02" material="sclera"/>
      <geom name="caregiver_right_sclera" class="prop" type="sphere" size="0.012" pos="0.084 -0.032 0.02" material="sclera"/>
      <geom name="caregiver_left_eye" class="prop" type="ellipsoid" size="0.001 0.0055 0.0055" pos="0.0955 0.032 0.02" material="iris"/>
      <geom name="caregiver_right_eye" class="prop" type="ellipsoid" size="0.001 0.0055 0.0055" pos="0.0955 -0.032 0.02" material="iris"/>
      <geom name="caregiver_left_brow" class="prop" type="capsule" fromto="0.092 0.018 0.043 0.087 0.048 0.045" size="0.003" material="hair"/>
      <geom name="caregiver_right_brow" class="prop" type="capsule" fromto="0.092 -0.018 0.043 0.087 -0.048 0.045" size="0.003" material="hair"/>
      <geom name="caregiver_nose" class="prop" type="ellipsoid" size="0.016 0.011 0.022" pos="0.098 0 -0.012" material="skin_dark"/>
      <geom name="caregiver_mouth" class="prop" type="ellipsoid" size="0.004 0.022 0.006" pos="0.088 0 -0.052" material="lips"/>
      <!-- Head-pose markers: thin discs facing +x on the nose tip and the middle of the mouth, their rims
           clear of the nose and lips (like the irises, fully visible). -->
      <geom name="caregiver_nose_tip" class="prop" type="ellipsoid" size="0.0008 0.004 0.004" pos="0.1142 0 -0.012" material="nose_tip"/>
      <geom name="caregiver_mouth_mark" class="prop" type="ellipsoid" size="0.0008 0.004 0.004" pos="0.0922 0 -0.052" material="mouth_mark"/>
      <site name="caregiver_gaze" pos="0.1 0 0.02" zaxis="1 0 0" size="0.003" rgba="1 1 1 0.5" group="4"/>
    </body>
  </worldbody>
</mujoco>
