<mujoco model="family0-81">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00829144 -0.313339 0.695489" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.481762 0.0932475 -0.450138 0.540069" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.482219 0.0293649 -0.491251 0.466791" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.499681 0.0953332 -0.440536 0.498075" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.533615 -0.0297786 -0.383709 0.513089" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.577927 0.0791833 -0.623983 0.609063" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.370379 0.0784695 -0.558251 0.325491" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0563963 0.023 0.001" pos="0.0279746 -0.285645 0.552705" quat="0.70706 0.70706 -0.00809392 -0.00809392" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0926075 0.0456991 0.001" pos="0.0869615 -0.397517 0.339111" quat="0.88857 0.365714 0.031487 0.275144" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.093809 0.0372325 0.001" pos="0.0381478 -0.424661 0.320827" quat="0.591172 -0.17076 0.0628876 0.785749" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.06831 0.0282878 0.001" pos="-0.0115306 -0.396134 0.438176" quat="0.440064 -0.201984 -0.18841 0.854428" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0989524 0.0342742 0.001" pos="0.048011 -0.518079 0.506083" quat="0.933062 0.262639 0.185872 0.160835" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0656151 0.0251072 0.001" pos="0.0609618 -0.624153 0.438128" quat="-0.459411 0.412408 -0.190412 0.763285" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0709799 0.0244777 0.001" pos="0.00516997 -0.506067 0.364312" quat="-0.261054 -0.0216854 -0.287597 0.921232" material="leaf"/>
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
    <body name="avocado" pos="0.0324101 -0.342877 0.589241" quat="0.990606 -0.0540992 -0.125592 0">
      <geom name="avocado_body" type="ellipsoid" size="0.020221 0.020221 0.0267024" pos="0 0 -0.00414431" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016732 0.016732 0.0253967" pos="0 0 0.00545005" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0288467 -0.00139769 0.00193604 0.0577536" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00139769 0.00193604 0.0577536 -0.00559076 0.00774417 0.0866605" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00559076 0.00774417 0.0866605 -0.0125792 0.0174244 0.115567" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
