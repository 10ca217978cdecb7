<mujoco model="family0-57">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00830185 -0.413147 0.647817" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.341155 0.0836279 -0.483485 0.402589" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.380563 0.0439496 -0.51286 0.372012" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.464663 -0.0173975 -0.654501 0.524101" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.520906 0.0173883 -0.447125 0.507803" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.473228 -0.0765989 -0.642072 0.499095" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.585689 -0.00901362 -0.648946 0.545079" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0566565 0.023 0.001" pos="-0.0185955 -0.325577 0.524174" quat="0.70687 0.70687 0.018288 0.018288" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0464736 0.0150726 0.001" pos="-0.0401755 -0.584541 0.381195" quat="0.533711 -0.0779362 -0.361543 0.760503" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0972259 0.0349642 0.001" pos="0.0131576 -0.624525 0.495514" quat="0.819917 -0.0533783 -0.210016 0.529888" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0599389 0.0272758 0.001" pos="0.0841411 -0.395359 0.457946" quat="-0.631086 0.267185 -0.0430379 0.726973" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0429069 0.0203035 0.001" pos="0.0663093 -0.543497 0.633749" quat="0.437464 0.0640012 0.620001 0.648173" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0743627 0.0312338 0.001" pos="0.0647916 -0.306295 0.564176" quat="0.144425 0.157769 0.358755 0.908595" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0767481 0.0297826 0.001" pos="0.0673494 -0.300454 0.598966" quat="0.764362 0.0552081 0.334213 0.548639" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.092919 0.0342603 0.001" pos="0.0643031 -0.653674 0.556029" quat="-0.311818 -0.075884 0.585876 0.744151" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0992195 0.0321319 0.001" pos="0.0463303 -0.594175 0.621294" quat="0.419744 -0.25124 -0.53064 0.692181" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0470805 0.0180702 0.001" pos="-0.0491492 -0.61393 0.561002" quat="-0.670893 -0.513322 0.0846942 0.528422" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0596711 0.022545 0.001" pos="0.0364345 -0.665425 0.353602" quat="0.808918 -0.26902 -0.388202 0.350113" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0557334 0.0185536 0.001" pos="0.0914697 -0.63377 0.60917" quat="0.78129 -0.140681 -0.185046 0.579269" material="leaf"/>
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
    <body name="avocado" pos="-0.0247709 -0.378141 0.56839" quat="0.988084 0.137915 0.0683272 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187775 0.0187775 0.0315579" pos="0 0 -0.0018949" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174115 0.0174115 0.0309608" pos="0 0 0.00249192" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0314528 0.000547865 -0.00130186 0.0501113" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000547865 -0.00130186 0.0501113 0.00219146 -0.00520744 0.0687698" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00219146 -0.00520744 0.0687698 0.00493078 -0.0117167 0.0874283" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
