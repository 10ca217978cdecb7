<mujoco model="family0-47">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0393807 -0.360436 0.669863" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.433255 -0.055951 -0.605127 0.457158" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.419701 -0.000839619 -0.413717 0.382081" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.500502 0.0137526 -0.632114 0.500396" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.352041 -0.0365414 -0.502835 0.402366" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.530351 -0.00772322 -0.439639 0.570852" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0537082 0.023 0.001" pos="-0.0282464 -0.321393 0.543884" quat="0.706056 0.706056 -0.038539 -0.038539" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0401337 0.0171597 0.001" pos="-0.0224153 -0.569417 0.65116" quat="-0.283607 -0.0800274 -0.0399586 0.95476" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0481432 0.021535 0.001" pos="0.0872814 -0.584174 0.472817" quat="0.925271 -0.243555 0.111093 0.268726" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.089851 0.0398629 0.001" pos="0.00779962 -0.457737 0.301427" quat="0.401799 -0.131879 -0.254914 0.869589" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0853394 0.0308417 0.001" pos="0.105873 -0.527874 0.319815" quat="0.364032 -0.0315582 -0.625012 0.689815" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.061244 0.0258252 0.001" pos="0.00544995 -0.347831 0.495868" quat="-0.565948 -0.608546 0.2867 0.476632" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0692121 0.0251377 0.001" pos="0.0711232 -0.685771 0.458179" quat="-0.839918 -0.535119 0.0901665 -0.00741876" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0835654 0.0316963 0.001" pos="-0.0651566 -0.48347 0.472399" quat="-0.765134 0.532436 -0.0145344 0.361761" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0858847 0.028939 0.001" pos="-0.0217493 -0.592451 0.429868" quat="0.891877 0.412354 0.055698 0.177248" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.138795 -0.330917 0.3" quat="0.972978 0 0 -0.230896" material="board"/>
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
    <body name="avocado" pos="-0.0287953 -0.370917 0.590488" quat="0.998123 -0.029531 -0.0536572 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187453 0.0187453 0.0191123" pos="0 0 -0.00581861" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131268 0.0131268 0.017279" pos="0 0 0.00765187" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0229309 -0.000221025 0.000638883 0.042131" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000221025 0.000638883 0.042131 -0.000884098 0.00255553 0.0613312" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000884098 0.00255553 0.0613312 -0.00198922 0.00574995 0.0805313" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
