<mujoco model="family0-91">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00176356 -0.363632 0.660519" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.48729 -0.0267108 -0.607819 0.457433" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.516829 0.0115707 -0.410411 0.513469" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.547525 0.0418128 -0.418633 0.580122" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.471536 0.00630162 -0.561705 0.4534" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.510423 0.0902995 -0.43539 0.486936" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.425276 0.0995785 -0.624862 0.43201" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.05029 0.023 0.001" pos="0.0384809 -0.32147 0.56822" quat="0.706956 0.706956 0.0146224 0.0146224" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0724211 0.0275199 0.001" pos="-0.0631032 -0.370887 0.33843" quat="-0.375946 -0.0149522 -0.0827001 0.922823" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0890229 0.0349961 0.001" pos="0.0838423 -0.620194 0.452892" quat="-0.496851 -0.479378 0.483745 0.537891" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.062786 0.0227277 0.001" pos="-0.0326921 -0.461249 0.539518" quat="-0.840671 -0.0434635 0.285625 0.458042" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0487638 0.0208598 0.001" pos="0.0996512 -0.695239 0.655777" quat="-0.599532 -0.650173 0.130752 0.448041" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0467611 0.0142152 0.001" pos="0.028318 -0.579707 0.652975" quat="-0.569436 0.210685 -0.437238 0.663459" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0728179 0.033259 0.001" pos="-0.0729737 -0.322808 0.403041" quat="-0.79213 0.478373 -0.343498 0.160306" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0735854 0.0306929 0.001" pos="-0.087054 -0.496925 0.322465" quat="0.220356 -0.372893 -0.464397 0.772483" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.042105 0.0169925 0.001" pos="-0.0760398 -0.644986 0.437019" quat="0.211483 0.0266132 0.0561909 0.975402" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0737694 0.0300544 0.001" pos="0.00905543 -0.55473 0.602066" quat="-0.546419 0.0124298 0.193656 0.81472" material="leaf"/>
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
    <body name="avocado" pos="0.029323 -0.361785 0.59128" quat="0.984938 0.0197386 -0.171777 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176604 0.0176604 0.0224911" pos="0 0 -0.00314148" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148807 0.0148807 0.0215013" pos="0 0 0.00413126" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0236325 -0.000645572 0.00011758 0.0409852" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000645572 0.00011758 0.0409852 -0.00258229 0.000470322 0.0583378" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00258229 0.000470322 0.0583378 -0.00581015 0.00105822 0.0756904" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
