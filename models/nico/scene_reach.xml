<!--
  Reaching scene (thesis ch. 4-5): Nico on its stand at the near edge of a
  table, and a phi 19.05 mm target ball that the experiment moves (mocap).
  Colours: the hand ball is saturated green, the target saturated red-orange;
  nothing else in the scene (robot, table, floor, sky) is saturated, so both
  balls can be found by colour segmentation.
-->
<mujoco model="nico_scene_reach">
  <include file="nico.xml"/>

  <!-- Frames the free camera on the robot and its workspace. -->
  <statistic center="0.35 0 0.95" extent="0.9"/>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <global azimuth="150" elevation="-20"/>
  </visual>

  <default>
    <!-- World geoms collide with every robot collision bit (see nico.xml). -->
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
    <material name="table" rgba="0.62 0.55 0.48 1" specular="0.1"/>
    <material name="table_leg" rgba="0.40 0.37 0.34 1"/>
    <material name="target" rgba="1 0.25 0 1" specular="0.1"/>
  </asset>

  <worldbody>
    <!-- A third-person view for videos and stills (nico.robot.video), never the robot's: from the front right: the robot, its right arm's workspace and the targets. -->
    <camera name="observer" pos="0.9239 -0.4635 1.319" xyaxes="0.342 0.9397 -0 -0.3971 0.1445 0.9063" fovy="45"/>
    <light name="key" pos="0.6 0.8 2.5" dir="-0.2 -0.3 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2"/>
    <light name="fill" pos="1.5 -1 2" dir="-0.6 0.4 -1" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false"/>
    <geom name="floor" class="world" type="plane" size="0 0 0.05" material="floor"/>

    <!-- Table: top at 0.70 m (the robot's seat height), near edge 0.07 m in
         front of the robot's midline, just clear of the belly. -->
    <body name="table">
      <geom name="table_top" class="world" type="box" size="0.45 0.6 0.02" pos="0.52 0 0.68" material="table"/>
      <geom name="table_leg1" class="world" type="box" size="0.025 0.025 0.33" pos="0.12 0.55 0.33" material="table_leg"/>
      <geom name="table_leg2" class="world" type="box" size="0.025 0.025 0.33" pos="0.12 -0.55 0.33" material="table_leg"/>
      <geom name="table_leg3" class="world" type="box" size="0.025 0.025 0.33" pos="0.92 0.55 0.33" material="table_leg"/>
      <geom name="table_leg4" class="world" type="box" size="0.025 0.025 0.33" pos="0.92 -0.55 0.33" material="table_leg"/>
    </body>

    <!-- Reaching target, moved by the experiment (in the thesis it sat on the
         tip of a TV antenna). Visual only: no contacts, so touching it never
         disturbs the arm. -->
    <body name="target" mocap="true" pos="0.22 -0.13 0.93">
      <geom name="target_ball" type="sphere" size="0.009525" material="target"
            contype="0" conaffinity="0" group="0"/>
      <site name="target" size="0.003" rgba="1 1 1 0.5" group="4"/>
    </body>
  </worldbody>
</mujoco>
