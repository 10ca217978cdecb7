<mujoco model="family0-6">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.030184 -0.377068 0.680666" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.583576 0.0788296 -0.515129 0.625368" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.444444 0.0642598 -0.429843 0.493785" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.377808 -0.0755921 -0.482524 0.381271" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.586163 0.0747726 -0.519874 0.585231" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0576364 0.023 0.001" pos="0.0355783 -0.316755 0.569121" quat="0.707022 0.707022 0.0109341 0.0109341" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0620051 0.0290421 0.001" pos="0.0132087 -0.493237 0.620033" quat="-0.0307232 -0.204072 -0.0779589 0.975363" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0507673 0.0200554 0.001" pos="-0.0317607 -0.488846 0.607192" quat="-0.280265 -0.0534166 0.615563 0.73463" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0858592 0.0388723 0.001" pos="0.0201216 -0.331353 0.421161" quat="-0.183199 -0.131066 -0.191109 0.955373" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0945423 0.0339626 0.001" pos="-0.03183 -0.313249 0.532064" quat="0.223134 -0.0157676 -0.217983 0.949972" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0603887 0.0181193 0.001" pos="0.00129993 -0.460277 0.310183" quat="0.0757576 0.0127685 -0.574017 0.815231" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0823665 0.0336954 0.001" pos="-0.0124533 -0.374311 0.39977" quat="0.190174 -0.0671562 -0.663925 0.720089" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0823741 0.0359277 0.001" pos="-0.0575113 -0.582471 0.545003" quat="-0.682625 0.290594 -0.492611 0.454875" material="leaf"/>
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
    <body name="avocado" pos="0.0313909 -0.370401 0.594657" quat="0.99862 0.03797 -0.0362773 0">
      <geom name="avocado_body" type="ellipsoid" size="0.017501 0.017501 0.0256102" pos="0 0 -0.00202859" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158513 0.0158513 0.024971" pos="0 0 0.00266774" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0256388 0.000560713 -1.3623e-05 0.0458018" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000560713 -1.3623e-05 0.0458018 0.00224285 -5.44921e-05 0.0659648" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00224285 -5.44921e-05 0.0659648 0.00504642 -0.000122607 0.0861278" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
