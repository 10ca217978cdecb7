<mujoco model="family0-61">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0369513 -0.401744 0.62988" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.352161 0.0187827 -0.520628 0.43035" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.417977 0.0588622 -0.661214 0.372543" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.598281 0.0791091 -0.409983 0.567809" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.435043 0.0372692 -0.48551 0.448209" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.519853 -0.0546546 -0.544933 0.474941" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.481583 0.0119256 -0.405623 0.441605" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0576334 0.023 0.001" pos="0.0574655 -0.326553 0.516087" quat="0.705417 0.705417 -0.0488581 -0.0488581" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0574965 0.0244718 0.001" pos="0.103514 -0.485259 0.527522" quat="0.821236 0.316719 0.215087 0.423081" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.058569 0.0269927 0.001" pos="0.0457318 -0.316918 0.356926" quat="0.487202 0.428841 0.453028 0.611142" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0447851 0.0188709 0.001" pos="-0.0355604 -0.558921 0.411162" quat="-0.433954 0.0831405 -0.0117195 0.897014" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0423219 0.0182233 0.001" pos="-0.0173019 -0.63848 0.507755" quat="-0.253064 -0.122485 -0.491302 0.824366" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0533291 0.0185682 0.001" pos="0.0702179 -0.641144 0.328172" quat="-0.932063 0.34216 -0.0693195 0.0968533" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0787351 0.0251037 0.001" pos="0.0622788 -0.51561 0.500652" quat="-0.612073 0.518251 -0.138653 0.580997" material="leaf"/>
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
    <body name="avocado" pos="0.0485331 -0.383391 0.529827" quat="0.985797 0.166469 0.0221866 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185598 0.0185598 0.018645" pos="0 0 -0.00483159" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0136544 0.0136544 0.0171227" pos="0 0 0.00635387" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0214766 -0.00178696 0.00171295 0.0476266" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00178696 0.00171295 0.0476266 -0.00714783 0.00685179 0.0737766" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00714783 0.00685179 0.0737766 -0.0160826 0.0154165 0.0999265" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
