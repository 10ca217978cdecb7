<mujoco model="family0-11">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0577543 -0.385615 0.703447" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.610295 -0.0321987 -0.481851 0.659067" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.34694 0.0766619 -0.528431 0.421259" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.584701 0.090539 -0.625155 0.643206" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.576102 0.0905101 -0.485136 0.574011" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0558333 0.023 0.001" pos="0.0356351 -0.305136 0.555391" quat="0.706743 0.706743 -0.0226862 -0.0226862" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0957631 0.0349409 0.001" pos="0.0937749 -0.415044 0.419925" quat="0.556077 -0.0331311 0.362931 0.746968" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0981013 0.0306895 0.001" pos="-0.0683997 -0.680531 0.536184" quat="-0.570756 -0.451688 0.265536 0.632224" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0745234 0.0243203 0.001" pos="-0.0875711 -0.62234 0.651052" quat="0.993962 -0.0987603 0.0437891 0.0192034" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0591018 0.0183568 0.001" pos="0.0165607 -0.427681 0.355431" quat="-0.963507 -0.264736 -0.0338039 0.0206536" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0409114 0.0179051 0.001" pos="-0.0329474 -0.643113 0.369672" quat="-0.861054 0.465299 -0.192921 -0.069751" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0618827 0.0238628 0.001" pos="0.0703394 -0.445444 0.641208" quat="0.60196 -0.17172 -0.433813 0.648045" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0887698 0.0281394 0.001" pos="-0.0140398 -0.436241 0.628818" quat="-0.897065 0.0995759 0.114006 0.415165" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0592169 0.0285791 0.001" pos="0.0207553 -0.522715 0.319966" quat="-0.283272 -0.212523 0.0112627 0.935128" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0835218 0.0365446 0.001" pos="-0.0497312 -0.312029 0.406655" quat="-0.943667 0.192466 0.086823 0.254775" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0431442 0.0131431 0.001" pos="-0.0803965 -0.437465 0.304279" quat="-0.0963511 0.246908 -0.553003 0.789899" material="leaf"/>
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
    <body name="avocado" pos="0.0424774 -0.365059 0.586136" quat="0.992391 0.0703788 0.101027 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224903 0.0224903 0.0207246" pos="0 0 -0.00732677" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149463 0.0149463 0.0184161" pos="0 0 0.0096352" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0260513 -0.000983346 -0.00041644 0.057264" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000983346 -0.00041644 0.057264 -0.00393338 -0.00166576 0.0884766" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00393338 -0.00166576 0.0884766 -0.00885011 -0.00374796 0.119689" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
