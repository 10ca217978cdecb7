<mujoco model="family0-33">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0324045 -0.3916 0.702471" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.465132 -0.0191962 -0.667182 0.531164" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.415481 0.0147501 -0.580453 0.388673" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.464495 0.00384577 -0.457685 0.517914" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.505899 -0.0656539 -0.605198 0.479071" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.316551 0.0497895 -0.580825 0.333741" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0530549 0.023 0.001" pos="-0.0312274 -0.319369 0.574001" quat="0.705256 0.705256 -0.051127 -0.051127" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0761636 0.0305285 0.001" pos="-0.0718548 -0.507595 0.340426" quat="-0.741995 -0.478947 0.321054 0.34202" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0686106 0.0316136 0.001" pos="0.0419769 -0.372014 0.502035" quat="-0.758217 -0.499579 0.25042 0.335883" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0891103 0.0278554 0.001" pos="0.0154719 -0.415495 0.407161" quat="-0.322127 0.348718 -0.34733 0.808698" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0599057 0.0287756 0.001" pos="-0.0580314 -0.699865 0.438872" quat="-0.939994 -0.160645 0.132258 0.270393" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0514882 0.0187784 0.001" pos="0.0859015 -0.436358 0.352356" quat="-0.828817 -0.208411 0.32946 0.401352" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0754175 0.0269619 0.001" pos="0.0664356 -0.662204 0.519546" quat="-0.941186 0.236567 -0.238464 -0.0366189" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0790931 0.0303621 0.001" pos="0.065523 -0.570838 0.328046" quat="0.588428 0.282296 0.559689 0.510695" material="leaf"/>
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
    <body name="avocado" pos="-0.029908 -0.377938 0.607383" quat="0.989815 0.140439 0.0233258 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189638 0.0189638 0.0222136" pos="0 0 -0.00286618" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0161806 0.0161806 0.0213105" pos="0 0 0.00376923" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0230798 -0.000774909 0.00147739 0.0470256" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000774909 0.00147739 0.0470256 -0.00309964 0.00590956 0.0709715" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00309964 0.00590956 0.0709715 -0.00697418 0.0132965 0.0949174" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
