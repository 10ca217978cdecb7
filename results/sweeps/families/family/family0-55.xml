<mujoco model="family0-55">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.02297 -0.368439 0.667411" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.619923 -0.0463432 -0.473824 0.630219" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.547898 0.0991674 -0.505102 0.593665" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.421841 -0.0339494 -0.49134 0.397315" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.523267 0.0020304 -0.665488 0.512137" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.593811 0.0841172 -0.502247 0.592877" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.518774 -0.0747421 -0.466528 0.538343" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.058565 0.023 0.001" pos="-0.00464417 -0.292095 0.554979" quat="0.70698 0.70698 -0.0133816 -0.0133816" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0448639 0.0141439 0.001" pos="0.0992972 -0.303542 0.621613" quat="-0.640373 0.590581 -0.191393 0.452223" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0616919 0.0233295 0.001" pos="-0.0760573 -0.377136 0.413159" quat="0.837812 -0.541823 -0.0536903 0.0402038" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0906837 0.0405519 0.001" pos="0.0391234 -0.661428 0.644467" quat="0.915398 -0.392069 -0.0263502 0.0873771" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.075047 0.025084 0.001" pos="-0.013889 -0.477164 0.561335" quat="0.800548 -0.27663 -0.211436 0.487743" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0697247 0.0284097 0.001" pos="0.0358972 -0.629762 0.602735" quat="-0.594347 -0.279565 0.39313 0.643462" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0668748 0.0274596 0.001" pos="-0.0483407 -0.676085 0.345716" quat="0.741088 -0.0911373 -0.0678805 0.661722" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0997292 0.0360842 0.001" pos="0.0400695 -0.377258 0.3417" quat="0.863589 -0.459819 -0.119073 0.169122" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0855821 0.0415563 0.001" pos="0.0608338 -0.651538 0.384851" quat="0.291066 0.230812 0.229279 0.899687" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0819029 0.0393673 0.001" pos="0.0301174 -0.488786 0.32517" quat="0.775885 -0.307696 -0.13391 0.534222" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0712432 0.0349077 0.001" pos="-0.031604 -0.445748 0.38054" quat="0.820491 -0.362868 -0.273613 0.346781" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.124404 -0.305812 0.3" quat="0.924918 0 0 -0.380166" material="board"/>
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
    <body name="avocado" pos="-0.0144036 -0.345812 0.578991" quat="0.990348 0.0788635 0.113977 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.01955 0.01955 0.0205151" pos="0 0 -0.00483078" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0147648 0.0147648 0.0189931" pos="0 0 0.00635281" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233459 0.00178162 -0.000873584 0.0478953" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00178162 -0.000873584 0.0478953 0.00712648 -0.00349434 0.0724448" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00712648 -0.00349434 0.0724448 0.0160346 -0.00786226 0.0969943" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
