<mujoco model="family0-4">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0152224 -0.368292 0.650715" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.354396 -0.0530332 -0.643429 0.314333" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.470954 -0.0501684 -0.43785 0.423893" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.419874 0.00517671 -0.615042 0.416142" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.371293 -0.0292709 -0.401939 0.375526" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.423477 0.0300114 -0.480757 0.459313" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0569335 0.023 0.001" pos="0.00746672 -0.310885 0.488172" quat="0.706996 0.706996 0.01252 0.01252" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0956535 0.0377376 0.001" pos="-0.0638854 -0.666504 0.416299" quat="-0.875493 -0.359413 0.102698 0.306246" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0933919 0.0329806 0.001" pos="0.00702544 -0.416519 0.414185" quat="0.958481 0.262238 -0.101439 0.0475009" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0509706 0.0195817 0.001" pos="-0.0669442 -0.432319 0.302375" quat="0.344728 -0.214691 -0.0294344 0.913348" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0538553 0.0177057 0.001" pos="0.0347234 -0.549015 0.55506" quat="-0.691893 0.133704 -0.0157203 0.709338" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0498366 0.0218215 0.001" pos="-0.0626465 -0.434527 0.569984" quat="0.330333 0.330165 0.24013 0.851004" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0510894 0.0177986 0.001" pos="-0.0352538 -0.324789 0.309084" quat="-0.66467 0.0453231 -0.0311256 0.745111" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0548405 0.0252964 0.001" pos="-0.0454933 -0.397413 0.342158" quat="0.120611 0.205795 0.119099 0.963803" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0626024 0.0249683 0.001" pos="0.0679089 -0.625039 0.41384" quat="0.150527 0.100954 -0.475206 0.861005" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0405634 0.014544 0.001" pos="0.0802972 -0.344381 0.327187" quat="0.371768 -0.00131918 -0.612113 0.697929" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0619648 0.0233099 0.001" pos="0.0662611 -0.50983 0.346754" quat="0.703742 -0.156555 -0.00907572 0.692933" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0418319 0.0131027 0.001" pos="0.102452 -0.516456 0.642049" quat="0.909564 -0.397885 -0.110834 0.0457894" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0547406 0.0243641 0.001" pos="0.025284 -0.381854 0.419453" quat="-0.0402596 -0.184939 -0.558796 0.807418" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0706053 0.0233485 0.001" pos="0.0574335 -0.355835 0.62053" quat="0.663214 0.369109 0.343015 0.553395" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0661264 0.0328353 0.001" pos="0.0400395 -0.590317 0.572138" quat="0.272266 -0.0235622 -0.667513 0.692634" material="leaf"/>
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
    <body name="avocado" pos="0.00582867 -0.365603 0.539651" quat="0.998933 0.0351578 0.0299419 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186569 0.0186569 0.027328" pos="0 0 -0.00234504" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167633 0.0167633 0.0265891" pos="0 0 0.00308388" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027673 0.000303041 0.000570928 0.0555623" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000303041 0.000570928 0.0555623 0.00121216 0.00228371 0.0834516" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00121216 0.00228371 0.0834516 0.00272737 0.00513835 0.111341" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
