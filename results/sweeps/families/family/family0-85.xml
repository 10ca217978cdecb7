<mujoco model="family0-85">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.023757 -0.334103 0.630311" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.357045 0.0664749 -0.440258 0.327053" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.419801 0.0115039 -0.5082 0.38119" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.361631 0.0381115 -0.643768 0.35046" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0566039 0.023 0.001" pos="-0.0119817 -0.287802 0.470668" quat="0.707103 0.707103 0.00227393 0.00227393" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0485471 0.0167405 0.001" pos="-0.0750685 -0.337741 0.609512" quat="0.141191 -0.0366461 -0.440519 0.885813" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0910593 0.0324551 0.001" pos="-0.0771079 -0.365309 0.559225" quat="0.993226 -0.114494 0.000736511 0.0198069" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0610815 0.0279563 0.001" pos="0.0466494 -0.529186 0.453604" quat="0.0197093 0.221561 -0.331582 0.916829" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.061124 0.0304487 0.001" pos="-0.0251728 -0.38987 0.307426" quat="0.291964 -0.235835 -0.00128695 0.926897" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0545219 0.018333 0.001" pos="-0.0467534 -0.616711 0.574439" quat="0.0338322 0.238713 0.506538 0.827823" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0687583 0.0323286 0.001" pos="0.0725922 -0.631507 0.558607" quat="-0.906818 0.390667 0.0689722 0.142493" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0978432 0.0427761 0.001" pos="-0.0818211 -0.475103 0.467687" quat="0.389273 -0.540849 -0.35873 0.653652" material="leaf"/>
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
    <geom name="spare_19" type="sphere" size="0.001" pos="69 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.00281781 -0.3378 0.519291" quat="0.995447 0.0453922 -0.0838102 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0207682 0.0207682 0.0245877" pos="0 0 -0.00980522" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131643 0.0131643 0.0214984" pos="0 0 0.0128945" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0323929 -0.000238732 0.00154164 0.0589829" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000238732 0.00154164 0.0589829 -0.000954928 0.00616654 0.085573" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000954928 0.00616654 0.085573 -0.00214859 0.0138747 0.112163" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
