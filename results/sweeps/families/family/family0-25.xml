<mujoco model="family0-25">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.011882 -0.395341 0.711854" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.546673 0.0061401 -0.426002 0.545487" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.501342 -0.0318354 -0.559691 0.516118" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.355928 -0.0104023 -0.573254 0.337219" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.542949 0.0291747 -0.550013 0.567593" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.44318 -0.0202193 -0.613596 0.484104" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0493383 0.023 0.001" pos="-0.0198691 -0.328783 0.542054" quat="0.706467 0.706467 -0.0300812 -0.0300812" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.040155 0.0168764 0.001" pos="0.063739 -0.303382 0.491522" quat="-0.7001 0.165379 -0.36356 0.59189" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0727483 0.0277857 0.001" pos="0.070506 -0.546462 0.581197" quat="0.219311 -0.049773 0.652097 0.724013" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0463133 0.0147755 0.001" pos="0.0747027 -0.616591 0.532169" quat="0.866703 -0.22505 -0.149412 0.41935" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0977925 0.0315503 0.001" pos="0.0772816 -0.456894 0.608212" quat="0.503458 -0.14612 -0.14453 0.83922" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0822632 0.0310759 0.001" pos="-0.0421682 -0.417108 0.364421" quat="-0.108238 0.0552735 0.226152 0.96648" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0987455 0.0420477 0.001" pos="-0.0418459 -0.513593 0.42125" quat="0.302064 -0.414956 -0.523931 0.679753" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.1219 -0.340129 0.3" quat="0.971912 0 0 -0.235346" material="board"/>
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
    <body name="avocado" pos="-0.0119002 -0.380129 0.595946" quat="0.998921 -0.00468698 -0.0462017 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183845 0.0183845 0.0209103" pos="0 0 -0.00765088" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0120599 0.0120599 0.0184997" pos="0 0 0.0100614" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0265612 0.00119003 -0.00181082 0.056129" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00119003 -0.00181082 0.056129 0.00476013 -0.00724327 0.0856968" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00476013 -0.00724327 0.0856968 0.0107103 -0.0162974 0.115265" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
