<mujoco model="family0-27">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0233388 -0.372517 0.629222" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.509012 0.0648449 -0.649287 0.502056" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.305738 0.0862319 -0.464276 0.302562" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.461557 -0.0782456 -0.444947 0.530914" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.382309 0.0463097 -0.526272 0.418989" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0466047 0.023 0.001" pos="0.0442643 -0.313099 0.523457" quat="0.704712 0.704712 -0.0581453 -0.0581453" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0448948 0.0149602 0.001" pos="-0.0273478 -0.664447 0.436229" quat="-0.554472 -0.26432 -0.037339 0.788227" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.046948 0.0178378 0.001" pos="-0.0201548 -0.399293 0.588425" quat="0.441212 -0.055351 -0.262834 0.856263" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0753226 0.0348991 0.001" pos="0.0393418 -0.366989 0.420949" quat="-0.749673 -0.633952 0.172075 -0.0805373" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0406955 0.0129717 0.001" pos="0.107638 -0.674229 0.514995" quat="0.811944 0.319837 -0.0970117 0.478581" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0878001 0.0342515 0.001" pos="0.0380185 -0.680043 0.456611" quat="0.75117 -0.648633 -0.0151911 0.121604" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0559785 0.0229521 0.001" pos="-0.036719 -0.354916 0.554218" quat="0.310108 0.0703579 -0.110281 0.941659" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0963069 0.047215 0.001" pos="-0.064315 -0.587152 0.625665" quat="0.991776 -0.0947545 0.0739251 0.044014" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0967005 0.046591 0.001" pos="-0.00971174 -0.688549 0.388191" quat="0.877544 0.195074 0.315504 0.303841" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0929854 0.0307814 0.001" pos="-0.0547603 -0.580926 0.659631" quat="0.283122 -0.274332 -0.549895 0.736342" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0932352 0.0395418 0.001" pos="0.00785176 -0.623457 0.594151" quat="0.760871 -0.0829214 -0.0834109 0.638155" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0555989 0.0194454 0.001" pos="0.0948827 -0.326562 0.494741" quat="0.777454 0.253532 0.209717 0.536008" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0616841 0.0308367 0.001" pos="-0.0831955 -0.414632 0.413866" quat="0.828262 -0.0662557 -0.192449 0.522069" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0406113 0.0202128 0.001" pos="0.0836268 -0.379408 0.371698" quat="-0.923607 0.360418 -0.128978 -0.0203241" material="leaf"/>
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
    <body name="avocado" pos="0.0437595 -0.364915 0.553905" quat="0.996055 0.0301538 -0.0834565 0">
      <geom name="avocado_body" type="ellipsoid" size="0.017546 0.017546 0.0186655" pos="0 0 -0.00720438" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0112708 0.0112708 0.0163956" pos="0 0 0.00947425" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0238698 -0.0008418 -0.000329016 0.0419074" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0008418 -0.000329016 0.0419074 -0.0033672 -0.00131606 0.0599449" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0033672 -0.00131606 0.0599449 -0.0075762 -0.00296114 0.0779825" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
