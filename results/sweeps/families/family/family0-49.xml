<mujoco model="family0-49">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.00565673 -0.314042 0.703165" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.348841 0.0845377 -0.402243 0.346401" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.494552 -0.0693464 -0.506008 0.460932" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.455745 -0.0735176 -0.451171 0.456013" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.597716 -0.0656364 -0.402789 0.551902" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.589897 0.0369002 -0.501847 0.566146" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0598309 0.023 0.001" pos="0.016484 -0.283816 0.570994" quat="0.706822 0.706822 -0.0200794 -0.0200794" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0410574 0.0143476 0.001" pos="0.0438263 -0.35587 0.498592" quat="-0.366969 0.0746131 -0.600935 0.706147" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0452802 0.0199599 0.001" pos="0.107979 -0.699957 0.309456" quat="0.844527 0.530172 -0.0483986 0.0578692" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.050352 0.0209862 0.001" pos="0.0906227 -0.658052 0.387958" quat="-0.868703 0.00746435 -0.19475 0.455381" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.07441 0.0300455 0.001" pos="-0.0142097 -0.468793 0.52951" quat="-0.35322 0.00341825 -0.545098 0.760323" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0849999 0.0392384 0.001" pos="0.021156 -0.621491 0.502117" quat="0.645982 -0.633032 -0.0930248 0.416322" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0539691 0.0210182 0.001" pos="0.00564594 -0.643407 0.597635" quat="0.568619 0.29586 0.544254 0.541227" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0845573 -0.300631 0.3" quat="0.968027 0 0 -0.250845" material="board"/>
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
    <body name="avocado" pos="0.0254427 -0.340631 0.58757" quat="0.992421 -0.0570084 -0.108857 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212721 0.0212721 0.0240913" pos="0 0 -0.0018334" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0193401 0.0193401 0.0235136" pos="0 0 0.00241104" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239247 0.000665421 0.00145455 0.0557456" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000665421 0.00145455 0.0557456 0.00266168 0.0058182 0.0875665" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00266168 0.0058182 0.0875665 0.00598879 0.0130909 0.119387" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
