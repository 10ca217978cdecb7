<mujoco model="family0-87">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0248369 -0.373979 0.604978" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.326275 0.0236291 -0.427477 0.348555" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.450994 -0.0502848 -0.652149 0.498273" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.40044 0.0377829 -0.579608 0.413462" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.351366 -0.0410338 -0.631072 0.356417" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.420188 -0.0677875 -0.468823 0.37709" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.419043 -0.0405631 -0.436466 0.37738" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0494132 0.023 0.001" pos="0.0413014 -0.313011 0.475046" quat="0.705296 0.705296 -0.0505766 -0.0505766" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.059252 0.0235174 0.001" pos="0.0589827 -0.521611 0.579164" quat="0.833109 -0.0337166 -0.0506746 0.54975" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0796779 0.0301835 0.001" pos="-0.026475 -0.405245 0.604741" quat="-0.0831176 0.248361 -0.242812 0.934051" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0980019 0.0333984 0.001" pos="-0.00806381 -0.437191 0.508503" quat="0.906411 0.0869096 0.190134 0.367036" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0687583 0.0286898 0.001" pos="-0.0767002 -0.445704 0.444077" quat="-0.85768 -0.259823 0.0253159 0.442985" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0945393 0.0311467 0.001" pos="0.0647072 -0.693075 0.433719" quat="0.161986 -0.0779737 -0.17786 0.967495" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0659637 0.0320121 0.001" pos="-0.0109243 -0.518027 0.56792" quat="-0.664317 0.38277 -0.124543 0.629809" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0790414 0.0367364 0.001" pos="0.00908572 -0.553285 0.344719" quat="-0.206302 0.340042 -0.313638 0.862231" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0517212 0.0227599 0.001" pos="0.0342859 -0.437918 0.63216" quat="-0.464402 0.608503 -0.260286 0.588477" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0766063 0.0365531 0.001" pos="-0.0362367 -0.330223 0.477363" quat="0.90461 0.0822836 -0.223646 0.353401" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0809274 0.0315081 0.001" pos="-0.000893506 -0.686758 0.474088" quat="0.751 -0.485932 -0.245898 0.373367" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0446283 0.0200783 0.001" pos="0.0818383 -0.662329 0.369689" quat="-0.794673 -0.31664 0.0976287 0.508628" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0535925 0.0220759 0.001" pos="0.106432 -0.328772 0.647663" quat="-0.351249 0.111851 -0.581503 0.725237" material="leaf"/>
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
    <body name="avocado" pos="0.0412343 -0.363912 0.516395" quat="0.998248 0.0591641 0.000597792 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186641 0.0186641 0.0241539" pos="0 0 -0.00896024" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0121783 0.0121783 0.0213308" pos="0 0 0.0117833" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0311141 -0.00183376 5.1771e-05 0.0504537" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00183376 5.1771e-05 0.0504537 -0.00733504 0.000207084 0.0697934" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00733504 0.000207084 0.0697934 -0.0165038 0.000465939 0.089133" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
