<mujoco model="family0-86">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.00921977 -0.36463 0.684995" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.573965 0.0467009 -0.576199 0.624963" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.6143 0.00271752 -0.596155 0.661637" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.31128 0.070589 -0.473487 0.364426" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.442008 -0.0169729 -0.573082 0.491381" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.607692 0.0184873 -0.626483 0.637948" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.343032 0.0279608 -0.660049 0.368639" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0525479 0.023 0.001" pos="0.0171827 -0.327031 0.538228" quat="0.707066 0.707066 0.00763841 0.00763841" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0544995 0.0232533 0.001" pos="0.0712907 -0.539748 0.394342" quat="-0.828296 -0.202128 0.147125 0.501422" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0475693 0.014325 0.001" pos="-0.0367632 -0.424564 0.363602" quat="0.940066 0.321978 0.0578393 0.0962345" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0412743 0.0142167 0.001" pos="-0.0144428 -0.514218 0.515101" quat="0.748115 -0.649764 -0.123273 -0.0541663" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0884462 0.0358646 0.001" pos="0.0784569 -0.440496 0.537179" quat="-0.897686 0.400727 0.164111 0.0815137" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0932724 0.0339696 0.001" pos="-0.0887479 -0.483761 0.641164" quat="0.851711 -0.154513 0.0859643 0.493279" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0710763 0.0218453 0.001" pos="0.0859949 -0.511472 0.634395" quat="-0.331395 0.0316565 0.474114 0.815102" material="leaf"/>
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
    <body name="avocado" pos="0.0181911 -0.379053 0.559913" quat="0.999579 0.0126594 -0.0261012 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183015 0.0183015 0.0241913" pos="0 0 -0.00533916" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.014052 0.014052 0.0225091" pos="0 0 0.00702136" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0275305 -0.000271313 0.0019544 0.0600119" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000271313 0.0019544 0.0600119 -0.00108525 0.00781759 0.0924934" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00108525 0.00781759 0.0924934 -0.00244182 0.0175896 0.124975" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
