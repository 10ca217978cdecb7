<mujoco model="family0-0">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0117661 -0.382248 0.619411" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.574369 -0.0739546 -0.461103 0.547205" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.576217 0.017463 -0.590086 0.581167" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.309062 -0.057629 -0.478813 0.343197" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.496923 -0.010938 -0.380837 0.574432" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.519373 0.0370827 -0.473466 0.519933" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0496536 0.023 0.001" pos="0.0253867 -0.323306 0.46363" quat="0.707104 0.707104 -0.00200318 -0.00200318" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0742918 0.02707 0.001" pos="0.0878976 -0.326383 0.428806" quat="-0.299675 -0.0293112 -0.17762 0.936903" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0450409 0.0210129 0.001" pos="0.0880549 -0.609137 0.524347" quat="-0.613981 -0.484378 0.242927 0.573927" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0670204 0.0307801 0.001" pos="-0.0782864 -0.565553 0.354101" quat="0.701593 -0.24989 0.0724055 0.663385" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0579218 0.0251612 0.001" pos="-0.0502974 -0.663699 0.50892" quat="0.799927 -0.0328124 -0.288963 0.524919" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0664226 0.0326081 0.001" pos="-0.0689009 -0.448357 0.633776" quat="0.00702514 -0.0367123 0.179231 0.983097" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0854637 0.0341414 0.001" pos="0.109019 -0.320423 0.465616" quat="-0.0721711 0.152264 -0.112842 0.979221" material="leaf"/>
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
    <geom name="spare_18" type="sphere" size="0.001" pos="68 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0209569 -0.373813 0.513097" quat="0.987338 0.0985104 -0.124339 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175826 0.0175826 0.0233569" pos="0 0 -0.00632198" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0127727 0.0127727 0.021365" pos="0 0 0.00831383" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276788 0.00193366 0.00140379 0.0534059" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00193366 0.00140379 0.0534059 0.00773462 0.00561517 0.079133" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00773462 0.00561517 0.079133 0.0174029 0.0126341 0.10486" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
