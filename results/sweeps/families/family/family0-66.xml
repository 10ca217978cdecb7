<mujoco model="family0-66">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0608645 -0.357077 0.681321" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.421439 -0.0565304 -0.512506 0.469617" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.480242 -0.0150558 -0.463895 0.484803" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.421305 0.0166778 -0.433108 0.472705" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.550751 0.0684459 -0.408242 0.590683" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.477435 -0.0628039 -0.493961 0.53212" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0458854 0.023 0.001" pos="0.0424718 -0.325543 0.556852" quat="0.706949 0.706949 0.0149275 0.0149275" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0818558 0.0407737 0.001" pos="0.0244158 -0.455982 0.53086" quat="0.893879 0.379259 -0.0910898 0.221012" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.06427 0.0245061 0.001" pos="-0.0589568 -0.684008 0.318675" quat="0.960338 0.241185 -0.117506 0.0759833" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0496675 0.0213704 0.001" pos="-0.015611 -0.317625 0.480012" quat="0.195522 -0.0322114 -0.0129006 0.980085" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0744591 0.0318602 0.001" pos="0.0500815 -0.59713 0.417745" quat="0.720255 0.201073 0.266731 0.607995" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0631956 0.0260298 0.001" pos="0.0143041 -0.405262 0.368767" quat="0.0567457 0.0571158 0.549175 0.83182" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0652735 0.0287724 0.001" pos="0.108476 -0.498037 0.449751" quat="-0.591773 -0.230894 0.581936 0.507783" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0439951 0.0217836 0.001" pos="-0.0858465 -0.383727 0.627441" quat="0.516515 -0.509302 -0.389548 0.567517" material="leaf"/>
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
    <body name="avocado" pos="0.0419205 -0.373662 0.591628" quat="0.986913 -0.039469 0.156346 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224539 0.0224539 0.0265238" pos="0 0 -0.000810577" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0215988 0.0215988 0.0262684" pos="0 0 0.00106596" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253344 -0.00109625 0.00103464 0.0476119" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00109625 0.00103464 0.0476119 -0.00438499 0.00413857 0.0698895" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00438499 0.00413857 0.0698895 -0.00986622 0.00931178 0.0921671" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
