<mujoco model="family0-51">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.054257 -0.367739 0.708472" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.304587 0.0201714 -0.3902 0.338978" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.3894 0.0996757 -0.592404 0.374192" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.406381 -0.00294983 -0.614279 0.363144" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.527301 -0.0627387 -0.525683 0.500063" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.579383 0.0116932 -0.512247 0.618824" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.552394 0.0922506 -0.618064 0.552746" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0542189 0.023 0.001" pos="0.0265132 -0.295414 0.564786" quat="0.705575 0.705575 0.0465123 0.0465123" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0612754 0.0191132 0.001" pos="0.083889 -0.651939 0.393261" quat="-0.820445 -0.26608 -0.0544539 0.503097" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.078575 0.0264959 0.001" pos="-0.0336461 -0.665346 0.600471" quat="-0.968366 -0.0954194 0.0563779 0.223572" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.063366 0.0260203 0.001" pos="-0.0861178 -0.690454 0.33221" quat="-0.000682252 0.182309 -0.45928 0.869382" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0708648 0.0250156 0.001" pos="0.0136343 -0.360094 0.319315" quat="-0.956232 0.186646 -0.218631 0.0546255" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.043351 0.0165914 0.001" pos="-0.0607162 -0.538273 0.578133" quat="-0.715998 -0.517075 0.124667 0.45215" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0526158 0.0168835 0.001" pos="-0.0798801 -0.637488 0.57466" quat="-0.144418 -0.00128641 -0.335423 0.930931" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0623956 0.0192672 0.001" pos="-0.085353 -0.694654 0.422612" quat="0.455606 0.194978 -0.0849234 0.864404" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0855874 0.0360271 0.001" pos="-0.0219266 -0.394263 0.561146" quat="0.847582 0.478653 0.227416 -0.0279107" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.078634 0.0357066 0.001" pos="0.083247 -0.53885 0.629329" quat="0.120334 -0.0778145 -0.152322 0.977887" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0524566 0.0200557 0.001" pos="-0.0249653 -0.58702 0.645152" quat="0.0656168 -0.0576173 -0.460224 0.883498" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0457175 0.0143757 0.001" pos="-0.0171944 -0.51852 0.434617" quat="-0.884014 0.136618 -0.227293 0.384958" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0528211 0.0210673 0.001" pos="0.103989 -0.537507 0.409618" quat="-0.419383 0.0606135 -0.0413134 0.904841" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0809448 -0.309274 0.3" quat="0.956454 0 0 -0.291882" material="board"/>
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
    <body name="avocado" pos="0.0290552 -0.349274 0.603646" quat="0.985239 0.0449652 0.165175 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212396 0.0212396 0.0266682" pos="0 0 -0.00112652" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0201341 0.0201341 0.0263133" pos="0 0 0.00148146" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0257947 -0.00117395 -0.000969859 0.05337" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00117395 -0.000969859 0.05337 -0.00469581 -0.00387944 0.0809452" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00469581 -0.00387944 0.0809452 -0.0105656 -0.00872873 0.108521" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
