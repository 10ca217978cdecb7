<mujoco model="family0-72">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0547876 -0.340976 0.64932" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.38489 0.0553481 -0.417264 0.343532" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.55061 0.00771805 -0.380974 0.558192" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.449518 -0.0357821 -0.589928 0.525702" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0511646 0.023 0.001" pos="0.0337048 -0.281941 0.493096" quat="0.706257 0.706257 0.0346504 0.0346504" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0795942 0.0337041 0.001" pos="0.0130046 -0.646144 0.398909" quat="0.494997 0.515362 0.247849 0.65418" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0464677 0.0162919 0.001" pos="0.0115704 -0.31368 0.317333" quat="0.897176 0.37263 -0.202479 0.123385" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0751871 0.0266176 0.001" pos="0.0404766 -0.45409 0.404945" quat="-0.909967 -0.0581793 -0.197597 0.359902" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.073203 0.0260739 0.001" pos="-0.0886171 -0.401857 0.498856" quat="0.544799 0.291131 0.268803 0.739041" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0621628 0.0248687 0.001" pos="-0.00416954 -0.508229 0.537468" quat="0.414103 -0.456897 -0.310049 0.723625" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0961137 0.0423245 0.001" pos="0.09486 -0.383908 0.579132" quat="0.79515 0.538112 -0.0812914 0.267515" material="leaf"/>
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
    <geom name="spare_19" type="sphere" size="0.001" pos="69 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_20" type="sphere" size="0.001" pos="70 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0242527 -0.335943 0.545955" quat="0.99281 -0.0460799 0.110479 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213724 0.0213724 0.0300375" pos="0 0 -0.00261674" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0191729 0.0191729 0.029213" pos="0 0 0.0034412" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0306542 0.000796183 -0.00164225 0.055983" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000796183 -0.00164225 0.055983 0.00318473 -0.006569 0.0813119" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00318473 -0.006569 0.0813119 0.00716564 -0.0147803 0.106641" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
