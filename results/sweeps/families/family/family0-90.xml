<mujoco model="family0-90">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0218007 -0.372571 0.628786" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.505535 0.00567834 -0.471827 0.492649" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.558635 0.0890391 -0.566501 0.568717" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.307006 0.000392561 -0.625752 0.346644" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.341926 -0.0737621 -0.448629 0.35929" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.572848 -0.0393983 -0.653552 0.626231" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0545515 0.023 0.001" pos="0.0327031 -0.288201 0.499297" quat="0.703658 0.703658 -0.0697546 -0.0697546" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0793807 0.0305633 0.001" pos="-0.00853477 -0.561135 0.653915" quat="-0.635772 -0.26386 0.395739 0.607917" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0639353 0.0261627 0.001" pos="-0.0263281 -0.469922 0.420466" quat="0.578319 0.217386 0.595115 0.513934" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0555964 0.0224003 0.001" pos="0.000586084 -0.519123 0.316278" quat="0.173154 -0.0409581 -0.359379 0.916071" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0429586 0.0146661 0.001" pos="0.023229 -0.570297 0.503884" quat="0.24627 0.0163333 -0.252522 0.935584" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.095548 0.0321587 0.001" pos="0.0430611 -0.560941 0.623269" quat="-0.963859 -0.24525 0.103542 -0.0103959" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0427277 0.018914 0.001" pos="-0.0184823 -0.539607 0.534992" quat="0.775759 0.629393 -0.00681201 0.0449015" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0847069 -0.29529 0.3" quat="0.970369 0 0 -0.241626" material="board"/>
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
    <body name="avocado" pos="0.0252931 -0.33529 0.53822" quat="0.986028 0.165709 -0.0170311 0">
      <geom name="avocado_body" type="ellipsoid" size="0.017783 0.017783 0.0227591" pos="0 0 -0.00352887" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0147173 0.0147173 0.0216472" pos="0 0 0.00464071" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0242879 -2.64632e-05 -0.000624258 0.0488051" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-2.64632e-05 -0.000624258 0.0488051 -0.000105853 -0.00249703 0.0733223" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000105853 -0.00249703 0.0733223 -0.000238169 -0.00561832 0.0978395" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
