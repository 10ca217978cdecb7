<mujoco model="family0-95">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0255866 -0.388034 0.690452" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.306221 -0.0748294 -0.441575 0.373001" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.617687 0.071039 -0.646206 0.659823" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.448002 0.0949107 -0.466824 0.483034" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.411581 0.0386696 -0.643559 0.458497" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.357314 -0.0772674 -0.516574 0.340437" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0582753 0.023 0.001" pos="0.0382215 -0.323779 0.550749" quat="0.704717 0.704717 0.0580876 0.0580876" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0415155 0.0129869 0.001" pos="0.0724725 -0.647623 0.633371" quat="-0.378897 -0.0740062 -0.275253 0.880452" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.070001 0.0235036 0.001" pos="0.043959 -0.699416 0.455651" quat="0.061628 -0.0440765 0.498301 0.863687" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0668931 0.0283226 0.001" pos="0.0279853 -0.625837 0.437501" quat="-0.592924 -0.537928 0.342076 0.491995" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.061577 0.0211076 0.001" pos="-0.0389815 -0.60539 0.30577" quat="0.210593 -0.140823 0.639751 0.72563" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0695709 0.0253261 0.001" pos="0.0906469 -0.426686 0.417151" quat="0.515063 -0.419317 -0.328006 0.671785" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0882373 0.0425311 0.001" pos="0.0601809 -0.300998 0.443111" quat="-0.964926 -0.221947 0.109055 0.0881217" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0426526 0.0172877 0.001" pos="-0.00152304 -0.635182 0.57133" quat="0.807512 -0.46008 -0.0937301 0.357023" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0451296 0.0168458 0.001" pos="0.0189836 -0.455869 0.644143" quat="0.915101 -0.0656975 -0.267264 0.294692" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.078002 -0.339088 0.3" quat="0.945075 0 0 -0.326855" material="board"/>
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
    <body name="avocado" pos="0.031998 -0.379088 0.570684" quat="0.999626 -0.0204156 0.0182195 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194295 0.0194295 0.0259173" pos="0 0 -0.00496059" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154209 0.0154209 0.0243544" pos="0 0 0.00652352" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0288779 -0.00119589 -0.00153582 0.0589151" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00119589 -0.00153582 0.0589151 -0.00478354 -0.00614329 0.0889522" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00478354 -0.00614329 0.0889522 -0.010763 -0.0138224 0.118989" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
