<mujoco model="family0-98">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.054611 -0.385926 0.669442" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.524856 -0.0739004 -0.381866 0.49638" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.445403 -0.0497969 -0.485961 0.429322" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.560879 -0.0302202 -0.611663 0.573299" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0588625 0.023 0.001" pos="0.0470055 -0.318893 0.542238" quat="0.707096 0.707096 0.00389635 0.00389635" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0613331 0.0245983 0.001" pos="0.0241192 -0.622186 0.392915" quat="-0.547651 -0.0850237 0.349771 0.755321" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0483664 0.0230108 0.001" pos="-0.0876795 -0.498516 0.367885" quat="0.876923 0.00694864 0.0519729 0.477762" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0697213 0.0234773 0.001" pos="-0.024905 -0.573164 0.428159" quat="-0.779807 -0.0123603 0.166619 0.603312" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0932323 0.0314666 0.001" pos="0.0461984 -0.566376 0.536568" quat="-0.462543 -0.193486 0.627053 0.596172" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0524928 0.0187532 0.001" pos="0.0725232 -0.34035 0.459467" quat="0.817949 -0.0346014 0.210242 0.534378" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0675526 0.0286357 0.001" pos="0.0529896 -0.570947 0.587772" quat="-0.501804 0.0512277 0.231535 0.831841" material="leaf"/>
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
    <geom name="spare_18" type="sphere" size="0.001" pos="68 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_19" type="sphere" size="0.001" pos="69 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_20" type="sphere" size="0.001" pos="70 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0493961 -0.374171 0.557767" quat="0.999642 0.019399 -0.0184319 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197949 0.0197949 0.0217534" pos="0 0 -0.00791093" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0130155 0.0130155 0.0192609" pos="0 0 0.0104034" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276644 0.00103723 -0.00082428 0.0557024" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00103723 -0.00082428 0.0557024 0.00414891 -0.00329712 0.0837405" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00414891 -0.00329712 0.0837405 0.00933504 -0.00741852 0.111779" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
