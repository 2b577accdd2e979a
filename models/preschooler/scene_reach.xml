<!--
  Reaching scene for the Preschooler: the robot at the near edge of a table and a phi 19.05 mm target ball
  the experiment moves (mocap). As in Nico's reaching scene, the hand ball is the only saturated green and
  the target the only saturated red-orange, so both are found by colour.
-->
<mujoco model="preschooler_scene_reach">
  <include file="preschooler.xml"/>

  <statistic center="0.35 0 1.0" extent="1.0"/>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <global azimuth="150" elevation="-20"/>
  </visual>

  <default>
    <default class="world">
      <geom contype="1" conaffinity="15" condim="3" group="0"/>
    </default>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.86 0.87 0.89" rgb2="0.62 0.63 0.66"
             width="256" height="256"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.55 0.55 0.56" rgb2="0.45 0.45 0.46"
             width="256" height="256"/>
    <material name="floor" texture="floor" texrepeat="6 6" reflectance="0.05"/>
    <material name="table" rgba="0.55 0.58 0.50 1" specular="0.1"/>
    <material name="table_leg" rgba="0.40 0.37 0.34 1"/>
    <material name="target" rgba="1 0.25 0 1" specular="0.1"/>
  </asset>

  <worldbody>
    <!-- The third-person view of videos and stills, from the front right. -->
    <camera name="observer" pos="1.05 -0.55 1.42" xyaxes="0.4636 0.8861 0 -0.3947 0.2065 0.8953" fovy="45"/>
    <light name="key" pos="0.6 0.8 2.5" dir="-0.2 -0.3 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2"/>
    <light name="fill" pos="1.5 -1 2" dir="-0.6 0.4 -1" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false"/>
    <geom name="floor" class="world" type="plane" size="0 0 0.05" material="floor"/>
    <!-- Table: top at the seat height, near edge just clear of the belly. -->
    <body name="table">
      <geom name="table_top" class="world" type="box" size="0.45 0.6 0.02" pos="0.55 0 0.68" material="table"/>
      <geom name="table_leg1" class="world" type="box" size="0.025 0.025 0.33" pos="0.15 0.55 0.33" material="table_leg"/>
      <geom name="table_leg2" class="world" type="box" size="0.025 0.025 0.33" pos="0.15 -0.55 0.33" material="table_leg"/>
      <geom name="table_leg3" class="world" type="box" size="0.025 0.025 0.33" pos="0.95 0.55 0.33" material="table_leg"/>
      <geom name="table_leg4" class="world" type="box" size="0.025 0.025 0.33" pos="0.95 -0.55 0.33" material="table_leg"/>
    </body>
    <body name="target" mocap="true" pos="0.30 -0.15 1.0">
      <geom name="target_ball" type="sphere" size="0.009525" material="target" contype="0" conaffinity="0" group="0"/>
      <site name="target" size="0.003" rgba="1 1 1 0.5" group="4"/>
    </body>
  </worldbody>
</mujoco>
