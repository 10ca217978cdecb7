<mujoco model="family0-3">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0192784 -0.375828 0.663652" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.384702 0.069525 -0.628066 0.410932" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.606691 0.0489724 -0.385848 0.631383" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.614667 0.0706685 -0.446526 0.680171" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.502077 -0.0158544 -0.521515 0.481522" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.548814 -0.0493859 -0.506841 0.568481" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0543741 0.023 0.001" pos="0.0410343 -0.33706 0.557258" quat="0.707002 0.707002 -0.0121679 -0.0121679" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0839732 0.0339256 0.001" pos="0.0328403 -0.422406 0.510773" quat="0.064541 -0.142822 -0.378896 0.912071" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0983102 0.0426893 0.001" pos="0.0490604 -0.421715 0.370374" quat="-0.0930546 0.170862 -0.00321062 0.980886" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0826972 0.0387703 0.001" pos="0.00518897 -0.59669 0.356209" quat="-0.519129 -0.11516 0.0613944 0.844674" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.049887 0.0237156 0.001" pos="0.0226825 -0.325374 0.439563" quat="-0.860754 0.337756 -0.328897 0.191962" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0889306 0.03054 0.001" pos="-0.0516822 -0.652943 0.48215" quat="0.872601 -0.428136 -0.126468 0.198172" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0639001 0.0229283 0.001" pos="-0.0765153 -0.390694 0.595642" quat="0.644652 0.0212284 0.13227 0.752647" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.080546 0.0331572 0.001" pos="0.015564 -0.55786 0.529472" quat="0.334793 0.105075 0.107384 0.930237" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0767405 0.0323967 0.001" pos="-0.0219352 -0.57872 0.49647" quat="0.247878 0.262351 0.612105 0.703602" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0925137 0.0451783 0.001" pos="-0.0043951 -0.362794 0.329277" quat="0.655399 -0.193804 0.14613 0.715219" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0976399 0.0410843 0.001" pos="-0.0534575 -0.311347 0.623171" quat="-0.0832025 0.150468 0.230838 0.95768" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0864134 0.0345816 0.001" pos="-0.0402885 -0.326286 0.458292" quat="0.835258 0.0377871 0.145247 0.52898" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0857318 0.0362501 0.001" pos="-0.0613996 -0.694505 0.456201" quat="0.523693 0.0801383 -0.0765291 0.84467" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0659359 0.0265346 0.001" pos="-0.0380902 -0.639082 0.371749" quat="0.648104 0.493808 0.201133 0.543747" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0833427 0.027461 0.001" pos="-0.026799 -0.496774 0.513975" quat="0.618716 0.152861 0.00559038 0.770579" material="leaf"/>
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
    <body name="avocado" pos="0.0358246 -0.379256 0.583822" quat="0.997603 -0.0660896 0.0204828 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179334 0.0179334 0.0189537" pos="0 0 -0.0071486" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.011626 0.011626 0.0167014" pos="0 0 0.0094009" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0241023 -0.00220045 -0.000787019 0.0423486" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00220045 -0.000787019 0.0423486 -0.00880179 -0.00314807 0.0605949" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00880179 -0.00314807 0.0605949 -0.019804 -0.00708317 0.0788412" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
