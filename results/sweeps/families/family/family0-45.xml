<mujoco model="family0-45">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0373192 -0.395586 0.655895" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.522321 0.00809486 -0.472379 0.543152" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.365528 0.0389621 -0.419427 0.328976" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.546943 0.0632466 -0.474796 0.580106" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.46447 0.0300593 -0.576456 0.542248" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.541395 0.0122653 -0.445366 0.498656" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.615701 -0.0543255 -0.482218 0.583784" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0534391 0.023 0.001" pos="0.0232586 -0.341974 0.542744" quat="0.706593 0.706593 -0.0269376 -0.0269376" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0619127 0.0190807 0.001" pos="0.104224 -0.669824 0.615974" quat="-0.71318 0.496512 -0.435436 0.235046" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0618981 0.0302016 0.001" pos="-0.0304868 -0.527857 0.521337" quat="-0.203938 -0.14862 0.223298 0.94152" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0913623 0.0382125 0.001" pos="0.0542345 -0.308979 0.437981" quat="-0.0353035 0.0276937 0.601776 0.797403" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0680275 0.0237039 0.001" pos="0.0930988 -0.657369 0.329895" quat="0.42375 -0.247942 -0.349953 0.797806" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0696335 0.0209851 0.001" pos="0.0811039 -0.487511 0.443294" quat="0.761525 -0.179054 -0.394426 0.482128" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0655785 0.0288404 0.001" pos="-0.0838051 -0.433259 0.596462" quat="-0.61329 -0.284709 0.153146 0.720668" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0516851 0.0189409 0.001" pos="-0.0802176 -0.370024 0.538932" quat="0.95795 -0.12811 0.228624 0.116836" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0786956 0.0328021 0.001" pos="0.0885213 -0.532078 0.478371" quat="0.910061 -0.280551 -0.134228 0.273976" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0879396 -0.345024 0.3" quat="0.923293 0 0 -0.384096" material="board"/>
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
    <body name="avocado" pos="0.0220604 -0.385024 0.581579" quat="0.993668 0.00404884 0.112285 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179044 0.0179044 0.0179535" pos="0 0 -0.00444634" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0133401 0.0133401 0.0165526" pos="0 0 0.00584725" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0203998 -0.000191003 -0.00110553 0.0389097" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000191003 -0.00110553 0.0389097 -0.000764014 -0.00442214 0.0574195" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000764014 -0.00442214 0.0574195 -0.00171903 -0.0099498 0.0759294" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
