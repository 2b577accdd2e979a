<!--
  The camera-calibration chessboard, a mocap body that `nico calibrate-cameras` moves in front of a robot's
  eye cameras; every robot's scene_calibration.xml includes it. The board is 9 x 7 squares of 18 mm (8 x 6
  inner corners) with an 18 mm white border, built from coplanar box geoms (one per square) so the corner
  positions are exact: the board's front face is the body's local z = 0 plane facing +z, local x along the
  9-square side, local y along the 7-square side, and the inner corner (i, j) (i = 0..7 along x, j = 0..5
  along -y) sits at local ((i - 3.5) 18 mm, (2.5 - j) 18 mm, 0). Geoms are visual only (no contacts).
  Squares are geoms rather than a builtin checker texture because MuJoCo generates a box's 2D texture
  coordinates itself, which would leave the corner positions to be measured instead of known by construction.
-->
<mujoco model="chessboard">
  <default>
    <default class="board">
      <geom type="box" contype="0" conaffinity="0" group="0"/>
    </default>
  </default>

  <asset>
    <material name="board_white" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="board_black" rgba="0.02 0.02 0.02 1" specular="0" shininess="0"/>
  </asset>

  <worldbody>
    <!-- Parked behind the robot until the calibration moves it. -->
    <body name="chessboard" mocap="true" pos="-0.6 0 1.0" quat="0.5 0.5 -0.5 -0.5">
      <geom name="sq_0_0" class="board" pos="-0.0720 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_0_1" class="board" pos="-0.0540 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_0_2" class="board" pos="-0.0360 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_0_3" class="board" pos="-0.0180 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_0_4" class="board" pos="0.0000 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_0_5" class="board" pos="0.0180 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_0_6" class="board" pos="0.0360 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_0_7" class="board" pos="0.0540 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_0_8" class="board" pos="0.0720 0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_1_0" class="board" pos="-0.0720 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_1_1" class="board" pos="-0.0540 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_1_2" class="board" pos="-0.0360 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_1_3" class="board" pos="-0.0180 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_1_4" class="board" pos="0.0000 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_1_5" class="board" pos="0.0180 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_1_6" class="board" pos="0.0360 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_1_7" class="board" pos="0.0540 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_1_8" class="board" pos="0.0720 0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_2_0" class="board" pos="-0.0720 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_2_1" class="board" pos="-0.0540 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_2_2" class="board" pos="-0.0360 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_2_3" class="board" pos="-0.0180 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_2_4" class="board" pos="0.0000 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_2_5" class="board" pos="0.0180 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_2_6" class="board" pos="0.0360 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_2_7" class="board" pos="0.0540 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_2_8" class="board" pos="0.0720 0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_3_0" class="board" pos="-0.0720 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_3_1" class="board" pos="-0.0540 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_3_2" class="board" pos="-0.0360 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_3_3" class="board" pos="-0.0180 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_3_4" class="board" pos="0.0000 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_3_5" class="board" pos="0.0180 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_3_6" class="board" pos="0.0360 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_3_7" class="board" pos="0.0540 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_3_8" class="board" pos="0.0720 0.0000 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_4_0" class="board" pos="-0.0720 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_4_1" class="board" pos="-0.0540 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_4_2" class="board" pos="-0.0360 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_4_3" class="board" pos="-0.0180 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_4_4" class="board" pos="0.0000 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_4_5" class="board" pos="0.0180 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_4_6" class="board" pos="0.0360 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_4_7" class="board" pos="0.0540 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_4_8" class="board" pos="0.0720 -0.0180 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_5_0" class="board" pos="-0.0720 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_5_1" class="board" pos="-0.0540 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_5_2" class="board" pos="-0.0360 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_5_3" class="board" pos="-0.0180 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_5_4" class="board" pos="0.0000 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_5_5" class="board" pos="0.0180 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_5_6" class="board" pos="0.0360 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_5_7" class="board" pos="0.0540 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_5_8" class="board" pos="0.0720 -0.0360 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_6_0" class="board" pos="-0.0720 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_6_1" class="board" pos="-0.0540 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_6_2" class="board" pos="-0.0360 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_6_3" class="board" pos="-0.0180 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_6_4" class="board" pos="0.0000 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_6_5" class="board" pos="0.0180 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_6_6" class="board" pos="0.0360 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="sq_6_7" class="board" pos="0.0540 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_white"/>
      <geom name="sq_6_8" class="board" pos="0.0720 -0.0540 -0.0010" size="0.0090 0.0090 0.0010" material="board_black"/>
      <geom name="border_top" class="board" pos="0 0.0720 -0.0010" size="0.0990 0.0090 0.0010" material="board_white"/>
      <geom name="border_bottom" class="board" pos="0 -0.0720 -0.0010" size="0.0990 0.0090 0.0010" material="board_white"/>
      <geom name="border_left" class="board" pos="-0.0900 0 -0.0010" size="0.0090 0.0630 0.0010" material="board_white"/>
      <geom name="border_right" class="board" pos="0.0900 0 -0.0010" size="0.0090 0.0630 0.0010" material="board_white"/>
    </body>
  </worldbody>
</mujoco>
