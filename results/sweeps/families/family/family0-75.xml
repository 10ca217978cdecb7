<mujoco model="family0-75">
  <compiler angle="radian"/>
  <visual><global offwidth="640" offheight="640"/><headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/></visual>
  <default><geom contype="0" conaffinity="0"/></default>
  <asset>
    <material name="ground" rgba="0.45 0.38 0.30 1"/>
    <material name="bark" rgba="0.40 0.28 0.18 1"/>
    <material name="leaf" rgba="0.18 0.45 0.16 1"/>
    <material name="avocado" rgba="0.22 0.32 0.10 1"/>
    <material name="peduncle" rgba="0.50 0.42 0.20 1"/>
    <material name="board" rgba="0.75 0.70 0.60 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="2 2 0.01" material="ground"/>
    <geom name="pot" type="box" size="0.07 0.07 0.015" pos="0.01 -0.5 0.015" material="bark"/>
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.62" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0226669 -0.375613 0.676044" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.333092 -0.0774045 -0.43016 0.411359" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.385277 0.004099 -0.669589 0.443011" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.574548 -0.0691405 -0.42526 0.557659" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.591287 0.0502026 -0.425553 0.669598" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.473491 0.0320768 -0.641877 0.443381" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0486801 0.023 0.001" pos="0.0112268 -0.331141 0.543295" quat="0.706332 0.706332 -0.0330975 -0.0330975" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0446579 0.0138846 0.001" pos="-0.0378633 -0.63285 0.468192" quat="-0.00880015 0.0875765 -0.607052 0.789773" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0649352 0.024211 0.001" pos="-0.0573662 -0.441116 0.656966" quat="-0.750545 -0.455166 0.161288 0.451101" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0904884 0.0408748 0.001" pos="-0.0344519 -0.451052 0.475413" quat="-0.162342 0.113843 -0.592193 0.78102" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0552232 0.0233445 0.001" pos="0.00170789 -0.653203 0.339098" quat="0.994847 0.0426113 -0.0895794 0.0209564" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0742292 0.0330329 0.001" pos="0.0379435 -0.582232 0.441832" quat="-0.227354 0.103201 -0.387493 0.887417" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.071724 0.0288599 0.001" pos="0.0445507 -0.681902 0.493872" quat="-0.856335 0.486265 0.105683 0.138088" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.107875 -0.344819 0.3" quat="0.975572 0 0 -0.219681" material="board"/>
    <geom name="spare_0" type="sphere" size="0.001" pos="50 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_1" type="sphere" size="0.001" pos="51 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_2" type="sphere" size="0.001" pos="52 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_3" type="sphere" size="0.001" pos="53 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_4" type="sphere" size="0.001" pos="54 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_5" type="sphere" size="0.001" pos="55 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_6" type="sphere" size="0.001" pos="56 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_7" type="sphere" size="0.001" pos="57 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_8" type="sphere" size="0.001" pos="58 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_9" type="sphere" size="0.001" pos="59 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_10" type="sphere" size="0.001" pos="60 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_11" type="sphere" size="0.001" pos="61 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_12" type="sphere" size="0.001" pos="62 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_13" type="sphere" size="0.001" pos="63 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_14" type="sphere" size="0.001" pos="64 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_15" type="sphere" size="0.001" pos="65 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_16" type="sphere" size="0.001" pos="66 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_17" type="sphere" size="0.001" pos="67 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.00212512 -0.384819 0.573741" quat="0.992689 -0.0904185 -0.0799511 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198051 0.0198051 0.0219576" pos="0 0 -0.00723952" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0134985 0.0134985 0.0196766" pos="0 0 0.00952046" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0271971 -0.000900336 -0.0010743 0.0531016" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000900336 -0.0010743 0.0531016 -0.00360134 -0.0042972 0.0790061" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00360134 -0.0042972 0.0790061 -0.00810302 -0.00966871 0.104911" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
