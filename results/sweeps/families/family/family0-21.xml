<mujoco model="family0-21">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.00662971 -0.35229 0.660751" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.454086 -0.0480701 -0.434079 0.436142" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.492769 0.0433468 -0.591264 0.458443" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.350865 -0.0543434 -0.536742 0.345531" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0450049 0.023 0.001" pos="0.0160033 -0.307015 0.487784" quat="0.706623 0.706623 -0.0261524 -0.0261524" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0602842 0.0247927 0.001" pos="-0.0384458 -0.541588 0.385186" quat="0.874975 -0.385286 0.121639 0.266792" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0417294 0.0199093 0.001" pos="-0.00185232 -0.489191 0.409484" quat="0.514133 -0.355283 -0.444228 0.641952" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0766946 0.0310634 0.001" pos="-0.0614356 -0.430342 0.385813" quat="-0.0893334 0.201442 -0.0198326 0.975217" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0682595 0.0291375 0.001" pos="0.0927549 -0.459465 0.567223" quat="-0.911842 -0.263954 0.131894 0.28544" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0509895 0.0184929 0.001" pos="-0.0512089 -0.668562 0.643036" quat="0.315054 0.0593753 -0.327237 0.888893" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0426423 0.0173435 0.001" pos="-0.0585636 -0.529014 0.597063" quat="-0.499859 -0.328379 0.416377 0.684791" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0481793 0.0205632 0.001" pos="-0.013752 -0.417214 0.360757" quat="0.211208 0.057118 0.165521 0.96163" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0454318 0.0188199 0.001" pos="-0.0337435 -0.504518 0.602768" quat="-0.751505 -0.380318 -0.0345563 0.537964" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.060468 0.0282415 0.001" pos="-0.0496323 -0.56707 0.301354" quat="0.947673 -0.0479073 -0.22482 0.221534" material="leaf"/>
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
    <body name="avocado" pos="0.00814408 -0.352152 0.538805" quat="0.999785 0.0182595 -0.00978909 0">
      <geom name="avocado_body" type="ellipsoid" size="0.020584 0.020584 0.0336434" pos="0 0 -0.00119303" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0196787 0.0196787 0.0332675" pos="0 0 0.00156891" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328364 9.69933e-05 0.000479437 0.0625163" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="9.69933e-05 0.000479437 0.0625163 0.000387973 0.00191775 0.0921962" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000387973 0.00191775 0.0921962 0.00087294 0.00431493 0.121876" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
