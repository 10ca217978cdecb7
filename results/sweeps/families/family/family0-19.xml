<mujoco model="family0-19">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0053903 -0.343956 0.634006" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.304464 0.0669654 -0.494379 0.333317" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.567438 -0.04216 -0.501934 0.644048" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.565531 0.0855793 -0.522921 0.52541" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.512023 0.0690706 -0.594053 0.521883" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.390706 -0.0475927 -0.424173 0.428914" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.471915 0.0691377 -0.60621 0.509555" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.057867 0.023 0.001" pos="-0.0201536 -0.309069 0.526651" quat="0.706732 0.706732 -0.0230339 -0.0230339" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0917324 0.035228 0.001" pos="-0.018124 -0.696132 0.549845" quat="-0.871602 -0.306778 0.276152 0.264457" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.066338 0.0232654 0.001" pos="0.100616 -0.642673 0.586451" quat="0.765082 -0.600493 -0.224594 -0.0601326" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0588212 0.0254659 0.001" pos="0.0825971 -0.547396 0.622289" quat="0.416584 0.016265 0.231374 0.87901" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0542539 0.017863 0.001" pos="0.0651069 -0.643493 0.330399" quat="0.495922 0.523545 0.262581 0.641103" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0456505 0.0170343 0.001" pos="0.0335842 -0.337431 0.405356" quat="-0.718355 -0.554864 0.00774427 0.419561" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0967016 0.0389065 0.001" pos="-0.0719458 -0.406492 0.345934" quat="-0.477822 0.036947 -0.541705 0.690563" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0451962 0.0151347 0.001" pos="0.0734812 -0.676739 0.315112" quat="-0.664537 -0.245521 0.350105 0.612811" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0957224 0.0389676 0.001" pos="0.062363 -0.674095 0.389004" quat="-0.579006 -0.19524 0.578646 0.540188" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0440312 0.0136296 0.001" pos="0.0953677 -0.535852 0.492859" quat="-0.133977 -0.106962 -0.230603 0.957826" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0538189 0.0170234 0.001" pos="-0.0401207 -0.513257 0.633833" quat="-0.96636 0.200624 0.0382758 0.156311" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0423178 0.0139656 0.001" pos="0.0105818 -0.661243 0.411993" quat="0.0219789 -0.219987 -0.239142 0.945481" material="leaf"/>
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
    <body name="avocado" pos="-0.0263083 -0.363097 0.543815" quat="0.996374 -0.0638671 0.0562195 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210816 0.0210816 0.0240003" pos="0 0 -0.00637977" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153961 0.0153961 0.0219903" pos="0 0 0.00838984" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0283801 0.00117156 0.000817322 0.0501418" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00117156 0.000817322 0.0501418 0.00468623 0.00326929 0.0719035" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00468623 0.00326929 0.0719035 0.010544 0.0073559 0.0936652" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
