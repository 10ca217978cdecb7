<mujoco model="family0-71">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.046627 -0.357921 0.69076" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.326604 0.0416175 -0.50721 0.282181" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.541856 0.0765924 -0.630849 0.548047" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.601881 -0.0154525 -0.543403 0.670635" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.490051 -0.0500674 -0.500995 0.562993" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.339654 -0.0726765 -0.569573 0.37485" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0528115 0.023 0.001" pos="-0.019888 -0.293936 0.531486" quat="0.705823 0.705823 0.0425933 0.0425933" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0945963 0.0400462 0.001" pos="0.0226564 -0.463377 0.411972" quat="0.775851 -0.612565 -0.136986 -0.0636714" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0798619 0.0356645 0.001" pos="0.0381766 -0.403496 0.539811" quat="-0.826497 -0.502362 0.24775 0.0561716" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0868171 0.0354111 0.001" pos="-0.0761477 -0.424141 0.646174" quat="-0.923417 -0.376023 -0.00215912 0.0768289" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0686994 0.0240064 0.001" pos="0.0295448 -0.551721 0.641966" quat="0.749929 -0.0567182 -0.0964415 0.651989" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0766073 0.0333133 0.001" pos="-0.0288321 -0.566465 0.585089" quat="0.41493 0.430654 0.276663 0.752215" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0403104 0.0168266 0.001" pos="-0.0628322 -0.63478 0.442846" quat="-0.865963 -0.424635 -0.150877 0.216862" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0856707 0.0414588 0.001" pos="0.093043 -0.393888 0.568786" quat="-0.930928 -0.363742 0.0310083 0.0101253" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0583662 0.0181817 0.001" pos="-0.0365192 -0.44005 0.652544" quat="-0.824033 0.155206 0.0281957 0.544137" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0785168 0.0277682 0.001" pos="0.0417281 -0.599102 0.4114" quat="0.840429 -0.410889 -0.0444106 0.350539" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0826746 0.032141 0.001" pos="-0.0378908 -0.664543 0.436482" quat="-0.469092 -0.38243 0.332134 0.723454" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0481232 0.0217665 0.001" pos="0.0642412 -0.372483 0.617703" quat="-0.902309 0.0292895 -0.0490105 0.427292" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0873083 0.0335013 0.001" pos="0.0709557 -0.692141 0.444739" quat="0.901052 -0.138434 -0.0305436 0.409889" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0612918 0.028461 0.001" pos="0.0829943 -0.590167 0.381929" quat="-0.330862 -0.0599124 0.287146 0.896933" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0679823 0.0215137 0.001" pos="-0.0743376 -0.479571 0.367222" quat="-0.209169 0.294009 -0.240067 0.901207" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.136137 -0.30501 0.3" quat="0.978916 0 0 -0.204263" material="board"/>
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
    <body name="avocado" pos="-0.0261366 -0.34501 0.571076" quat="0.999638 -0.023518 -0.0130313 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198493 0.0198493 0.0311289" pos="0 0 -0.00152137" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0186615 0.0186615 0.0306495" pos="0 0 0.00200071" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0306503 -0.00193035 -0.00205957 0.0602462" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00193035 -0.00205957 0.0602462 -0.00772139 -0.00823828 0.0898421" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00772139 -0.00823828 0.0898421 -0.0173731 -0.0185361 0.119438" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
