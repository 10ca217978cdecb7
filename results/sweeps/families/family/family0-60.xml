<mujoco model="family0-60">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0158031 -0.350398 0.702653" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.458177 0.0524204 -0.420769 0.443471" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.440599 0.0246456 -0.591273 0.466451" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.510967 0.0911471 -0.46741 0.515819" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.328888 -0.0563597 -0.419075 0.398855" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.586742 -0.04144 -0.526012 0.593758" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.491945 -0.0129057 -0.389248 0.498538" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0543602 0.023 0.001" pos="0.01398 -0.30745 0.587294" quat="0.706854 0.706854 0.0189186 0.0189186" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0576253 0.0242865 0.001" pos="-0.0246741 -0.656982 0.373186" quat="0.189841 0.149092 0.114036 0.963705" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0944721 0.0363071 0.001" pos="0.104828 -0.63742 0.456329" quat="-0.227746 -0.0496978 -0.312526 0.920863" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0782597 0.0289966 0.001" pos="0.0270105 -0.599705 0.327353" quat="0.273008 -0.324051 -0.520594 0.741242" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0591423 0.0277105 0.001" pos="-0.0108589 -0.642849 0.52809" quat="0.140559 0.101047 -0.450467 0.875849" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0716876 0.0274166 0.001" pos="0.0668771 -0.630136 0.304926" quat="0.734082 0.226576 -0.100177 0.632259" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.054638 0.0174208 0.001" pos="0.0812323 -0.679023 0.35944" quat="-0.822804 0.565994 -0.0509447 -0.00697876" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0963859 0.0316529 0.001" pos="-0.000607038 -0.313782 0.513052" quat="-0.631079 0.0468656 0.111015 0.766302" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0917359 0.0374432 0.001" pos="-0.0406677 -0.531416 0.486968" quat="-0.810365 0.168021 -0.217093 0.517637" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0925946 0.0293701 0.001" pos="0.0423107 -0.302003 0.337532" quat="-0.97201 0.0916658 -0.0529758 0.20973" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0894742 0.0385714 0.001" pos="-0.00333526 -0.562576 0.453324" quat="0.789507 0.548009 0.209273 0.180471" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.053242 0.0211667 0.001" pos="0.100874 -0.497794 0.558257" quat="-0.626339 -0.229358 -0.0230194 0.744691" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0468267 0.0192317 0.001" pos="0.0567644 -0.673204 0.373868" quat="0.193674 0.134201 0.62256 0.746257" material="leaf"/>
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
    <body name="avocado" pos="0.0182 -0.347701 0.605079" quat="0.998638 0.0378231 0.0359442 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182506 0.0182506 0.022074" pos="0 0 -0.000825978" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174052 0.0174052 0.0218137" pos="0 0 0.00108622" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0209 -0.00104477 0.000519513 0.0462916" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00104477 0.000519513 0.0462916 -0.0041791 0.00207805 0.0716831" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0041791 0.00207805 0.0716831 -0.00940297 0.00467561 0.0970747" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
