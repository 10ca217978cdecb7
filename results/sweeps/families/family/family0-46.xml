<mujoco model="family0-46">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.578081 0.00250166 -0.336782 0.598081" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.488781 -0.0240985 -0.498763 0.513825" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.511257 -0.0706501 -0.469735 0.527651" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.59657 0.0717572 -0.532659 0.629031" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0525272 0.023 0.001" pos="0.00232437 -0.293796 0.474917" quat="0.703984 0.703984 -0.0663797 -0.0663797" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0897178 0.0416585 0.001" pos="0.0216466 -0.51106 0.384971" quat="0.0602779 0.233191 -0.065701 0.968335" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0585397 0.0285682 0.001" pos="0.00728192 -0.420454 0.537579" quat="-0.84148 0.407842 -0.322403 0.147085" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0634489 0.024122 0.001" pos="0.0479903 -0.502275 0.349631" quat="-0.207224 0.181223 -0.169654 0.946274" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0756251 0.0251109 0.001" pos="0.0434593 -0.434347 0.492843" quat="0.0792367 -0.0262456 0.100061 0.991474" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0691534 0.024274 0.001" pos="0.0159241 -0.698885 0.484713" quat="0.280017 -0.0589491 0.544094 0.788719" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.092113 0.0392738 0.001" pos="0.0854888 -0.332048 0.583268" quat="-0.668385 -0.155485 0.137267 0.714313" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0445878 0.0173179 0.001" pos="-0.0772395 -0.471541 0.4214" quat="-0.603229 0.506591 -0.209908 0.579153" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0912012 0.0380753 0.001" pos="-0.076497 -0.544851 0.43938" quat="-0.67334 0.403194 -0.480897 0.390879" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0646812 0.0248773 0.001" pos="0.100507 -0.691492 0.54969" quat="-0.887431 -0.432558 0.137253 0.080757" material="leaf"/>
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
    <body name="avocado" pos="0.000195841 -0.339865 0.511661" quat="0.999209 0.00462711 -0.0395055 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223938 0.0223938 0.0303953" pos="0 0 -0.000693106" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0217526 0.0217526 0.0301769" pos="0 0 0.000911482" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0290884 0.00101336 0.000431248 0.0480376" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00101336 0.000431248 0.0480376 0.00405343 0.00172499 0.0669868" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00405343 0.00172499 0.0669868 0.00912021 0.00388124 0.085936" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
