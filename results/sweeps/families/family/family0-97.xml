<mujoco model="family0-97">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0112044 -0.392309 0.659409" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.481549 0.0557223 -0.520938 0.534412" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.538785 0.0510267 -0.594421 0.556502" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.411046 0.0466187 -0.662303 0.40028" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.309408 0.0601027 -0.458971 0.380761" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.326427 -0.0170116 -0.530829 0.28614" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.544158 0.0793084 -0.398812 0.540026" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0587328 0.023 0.001" pos="-0.0276348 -0.336155 0.550921" quat="0.705497 0.705497 -0.0476864 -0.0476864" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0551457 0.022946 0.001" pos="0.0864622 -0.5767 0.464264" quat="-0.6682 -0.641229 0.0429411 0.374819" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0560836 0.0271685 0.001" pos="-0.0861213 -0.54705 0.399288" quat="0.209128 -0.0740713 0.543573 0.80951" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.063799 0.0275032 0.001" pos="0.00263055 -0.528978 0.301944" quat="0.126064 0.0516781 -0.673686 0.72635" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0532621 0.0240775 0.001" pos="0.0848244 -0.468273 0.491567" quat="0.0159896 0.180957 -0.51461 0.837959" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0870232 0.0380846 0.001" pos="-0.0111904 -0.630552 0.364947" quat="0.51599 -0.116428 -0.543453 0.651811" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0790548 0.0310786 0.001" pos="-0.0316 -0.460573 0.650659" quat="0.730666 -0.474998 -0.418356 0.255893" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0733195 0.0227186 0.001" pos="-0.0628314 -0.331406 0.463548" quat="0.437688 0.0407842 -0.210389 0.873214" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0526111 0.0228794 0.001" pos="0.046284 -0.591066 0.637235" quat="0.322715 -0.253135 -0.0335301 0.911402" material="leaf"/>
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
    <body name="avocado" pos="-0.0242458 -0.382804 0.569625" quat="0.999998 -0.00176236 -0.000557149 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198867 0.0198867 0.0249145" pos="0 0 -0.00063977" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0192473 0.0192473 0.0247129" pos="0 0 0.000841341" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0235542 0.00146016 -0.00109131 0.0456148" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00146016 -0.00109131 0.0456148 0.00584064 -0.00436522 0.0676753" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00584064 -0.00436522 0.0676753 0.0131414 -0.00982175 0.0897358" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
