<mujoco model="family0-17">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0104662 -0.351081 0.616132" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.513312 -0.0714506 -0.555625 0.552087" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.588997 0.0902798 -0.565188 0.613922" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.598886 -0.0718679 -0.387144 0.608009" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0566168 0.023 0.001" pos="-0.0254861 -0.29104 0.510667" quat="0.706776 0.706776 0.0216241 0.0216241" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.064117 0.0306847 0.001" pos="-0.0553875 -0.524691 0.510848" quat="-0.0240143 -0.253361 0.488453 0.834653" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0884784 0.0316807 0.001" pos="-0.0277385 -0.631372 0.531437" quat="0.0585404 0.227451 -0.0936639 0.967505" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0785938 0.0241 0.001" pos="-0.0153893 -0.479831 0.554549" quat="-0.93499 -0.299824 0.0373883 0.185749" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0872271 0.0379041 0.001" pos="0.0297324 -0.634308 0.658107" quat="0.467609 -0.471738 -0.344557 0.663389" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0856629 0.036091 0.001" pos="0.0215274 -0.61556 0.451529" quat="0.461174 -0.313617 -0.128329 0.820058" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0615281 0.023213 0.001" pos="-0.0505392 -0.481894 0.452065" quat="0.266261 -0.107209 -0.235438 0.928537" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0646394 0.0223006 0.001" pos="0.061937 -0.488331 0.304065" quat="-0.32955 0.0467756 0.382764 0.861801" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0663752 0.0248118 0.001" pos="-0.0653986 -0.499799 0.467585" quat="-0.522216 0.217516 -0.592517 0.573499" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0953236 0.0313023 0.001" pos="0.038695 -0.619786 0.429111" quat="-0.805842 0.377724 -0.240106 0.387675" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0858049 0.0321002 0.001" pos="0.106977 -0.456934 0.380005" quat="-0.122799 -0.0136023 -0.486199 0.86507" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0716613 0.0216809 0.001" pos="0.0755896 -0.417339 0.393814" quat="-0.857298 0.186784 -0.249187 0.409947" material="leaf"/>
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
    <body name="avocado" pos="-0.0188428 -0.349757 0.532163" quat="0.999986 -0.00146415 0.00508036 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210412 0.0210412 0.0284811" pos="0 0 -0.0026936" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0187064 0.0187064 0.0276324" pos="0 0 0.00354227" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291747 0.000835892 -0.00017443 0.0474649" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000835892 -0.00017443 0.0474649 0.00334357 -0.00069772 0.0657552" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00334357 -0.00069772 0.0657552 0.00752303 -0.00156987 0.0840455" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
