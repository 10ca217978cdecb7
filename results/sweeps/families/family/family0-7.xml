<mujoco model="family0-7">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0159083 -0.33171 0.648586" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.314732 0.0935581 -0.523197 0.361211" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.470014 0.0675436 -0.510615 0.435973" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.50541 -0.0489067 -0.432904 0.543948" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.600739 0.0332345 -0.612451 0.623167" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.546967 0.0481399 -0.577311 0.582163" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.599286 0.0432658 -0.56981 0.667685" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0493624 0.023 0.001" pos="0.0056507 -0.313761 0.53917" quat="0.705917 0.705917 0.0410072 0.0410072" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0879562 0.0376764 0.001" pos="-0.0350385 -0.670518 0.545976" quat="0.370029 -0.288003 -0.591357 0.656072" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0629992 0.020977 0.001" pos="0.0225323 -0.35728 0.328099" quat="0.420755 -0.0289718 0.504218 0.753585" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0910017 0.0326016 0.001" pos="0.00924866 -0.525633 0.516646" quat="0.55366 -0.3795 -0.109302 0.73314" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0510301 0.0160669 0.001" pos="-0.0767576 -0.683377 0.498983" quat="-0.806602 0.506 -0.283997 0.112706" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0737922 0.0231765 0.001" pos="0.104136 -0.433213 0.561271" quat="-0.870128 0.121796 -0.112028 0.464211" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0741246 0.0299269 0.001" pos="-0.0629382 -0.654712 0.488009" quat="-0.342876 0.173813 0.0711189 0.920417" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0736484 0.0338101 0.001" pos="-0.0141705 -0.597371 0.410465" quat="0.0589786 -0.280443 -0.394206 0.873198" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0754429 0.0326234 0.001" pos="-0.0718696 -0.566663 0.546376" quat="0.07526 -0.224974 -0.26589 0.934358" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0895181 0.0346133 0.001" pos="0.0121921 -0.501134 0.387718" quat="-0.658733 -0.583586 0.203666 0.428975" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.111453 -0.315898 0.3" quat="0.969854 0 0 -0.243685" material="board"/>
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
    <body name="avocado" pos="-0.00145298 -0.355898 0.55935" quat="0.990988 -0.0937613 0.0956629 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206333 0.0206333 0.0205968" pos="0 0 -0.00511581" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153612 0.0153612 0.0189849" pos="0 0 0.00672764" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0237126 -3.43927e-05 0.000763083 0.0470816" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-3.43927e-05 0.000763083 0.0470816 -0.000137571 0.00305233 0.0704506" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000137571 0.00305233 0.0704506 -0.000309535 0.00686775 0.0938197" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
