<mujoco model="family0-13">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0385776 -0.390616 0.670598" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.590661 0.0238367 -0.666816 0.641533" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.402885 0.0913613 -0.384616 0.431228" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.590508 -0.0157322 -0.597604 0.635431" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.478834 -0.0755545 -0.575381 0.429956" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0528622 0.023 0.001" pos="0.0168502 -0.330559 0.512057" quat="0.703978 0.703978 -0.0664441 -0.0664441" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0763635 0.0331577 0.001" pos="0.099783 -0.615556 0.330284" quat="0.539891 -0.107038 -0.505521 0.664462" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.073587 0.033376 0.001" pos="-0.0555994 -0.362546 0.461688" quat="0.146838 0.146733 -0.407243 0.889416" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0768033 0.0322881 0.001" pos="0.00790903 -0.632038 0.385654" quat="0.334801 -0.252957 0.0182916 0.907516" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0931407 0.040819 0.001" pos="-0.0360557 -0.301888 0.508246" quat="0.749804 0.597933 0.18041 0.218452" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0866804 0.0387381 0.001" pos="0.0162728 -0.643446 0.574493" quat="-0.457764 0.201625 -0.00594001 0.865889" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0981467 0.032946 0.001" pos="-0.0219346 -0.341755 0.330872" quat="0.485465 -0.151924 -0.520756 0.685607" material="leaf"/>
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
    <body name="avocado" pos="0.0174964 -0.377798 0.554923" quat="0.999483 0.021105 0.0242446 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187265 0.0187265 0.0225637" pos="0 0 -0.00800654" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0124278 0.0124278 0.0200411" pos="0 0 0.0105291" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0285702 0.00171525 -0.000878295 0.0580462" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00171525 -0.000878295 0.0580462 0.006861 -0.00351318 0.0875223" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.006861 -0.00351318 0.0875223 0.0154373 -0.00790465 0.116998" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
