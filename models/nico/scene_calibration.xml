<!--
  Camera-calibration scene: Nico and the mocap chessboard (../props/chessboard.xml) that
  `nico calibrate-cameras` moves in front of the eye cameras.
-->
<mujoco model="nico_scene_calibration">
  <include file="nico.xml"/>
  <include file="../props/chessboard.xml"/>

  <statistic center="0.35 0 0.95" extent="0.9"/>

  <visual>
    <headlight ambient="0.55 0.55 0.55" diffuse="0.45 0.45 0.45" specular="0 0 0"/>
    <global azimuth="150" elevation="-20"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.56 0.58" rgb2="0.40 0.41 0.43"
             width="256" height="256"/>
  </asset>

  <worldbody>
    <light name="key" pos="0.6 0.3 2.5" dir="-0.2 -0.1 -1" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false"/>
  </worldbody>
</mujoco>
