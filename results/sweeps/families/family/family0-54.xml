<mujoco model="family0-54">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0269211 -0.346485 0.717823" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.345079 0.054476 -0.66135 0.313847" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.478195 0.0893545 -0.499266 0.538943" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.520237 0.0823614 -0.436736 0.568192" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.352489 0.0312899 -0.456524 0.404194" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.564875 0.0137734 -0.585845 0.559796" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0589457 0.023 0.001" pos="0.0487864 -0.301534 0.56486" quat="0.70387 0.70387 0.0675818 0.0675818" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0892328 0.0331377 0.001" pos="0.0754478 -0.415115 0.45497" quat="-0.459225 0.125143 0.19771 0.856949" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0666195 0.0218752 0.001" pos="-0.0143234 -0.627283 0.549111" quat="0.158378 0.325677 0.502864 0.784843" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0578111 0.025582 0.001" pos="0.092986 -0.695472 0.425177" quat="0.74053 0.371902 0.392855 0.398709" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0718908 0.0223033 0.001" pos="0.0993919 -0.559444 0.647758" quat="0.287018 0.180126 -0.0391071 0.940024" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0886512 0.0330815 0.001" pos="-0.0686028 -0.474673 0.43783" quat="-0.471298 0.0658908 -0.374897 0.795606" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0452585 0.0167096 0.001" pos="-0.0784347 -0.666413 0.359966" quat="-0.58776 -0.42634 0.226055 0.649362" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0665628 0.020608 0.001" pos="-0.0522813 -0.49258 0.362156" quat="0.729758 0.226239 -0.129382 0.632084" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0576754 0.0177577 0.001" pos="0.0894303 -0.55001 0.427846" quat="-0.0225047 0.102341 0.151937 0.98282" material="leaf"/>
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
    <body name="avocado" pos="0.0482796 -0.354491 0.593596" quat="0.997761 -0.0660241 -0.0106688 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201007 0.0201007 0.0217218" pos="0 0 -0.00631796" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142842 0.0142842 0.0197313" pos="0 0 0.00830855" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0260398 -0.00207752 -0.000940103 0.0589016" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00207752 -0.000940103 0.0589016 -0.00831007 -0.00376041 0.0917634" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00831007 -0.00376041 0.0917634 -0.0186977 -0.00846093 0.124625" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
