<mujoco model="family0-40">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0365884 -0.380188 0.62752" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.487166 0.0157929 -0.555653 0.45145" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.556962 0.0366116 -0.618493 0.512017" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.333873 -0.077345 -0.390403 0.360281" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.432994 -0.0129617 -0.433864 0.443446" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.59782 0.0374802 -0.6158 0.662696" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.536588 -0.0426347 -0.496267 0.554995" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0572747 0.023 0.001" pos="0.0470759 -0.326445 0.469163" quat="0.705049 0.705049 0.0539052 0.0539052" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0989136 0.0324395 0.001" pos="0.105434 -0.300941 0.573028" quat="0.138397 -0.195311 -0.052965 0.969482" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0648639 0.0295734 0.001" pos="-0.0800564 -0.692069 0.481257" quat="0.619109 -0.514253 -0.178921 0.565892" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0810104 0.032197 0.001" pos="0.0416149 -0.628584 0.400503" quat="0.573836 -0.326442 -0.38072 0.647456" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0969519 0.0362901 0.001" pos="-0.0261802 -0.374603 0.618052" quat="0.669854 -0.0502488 0.282675 0.684738" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0502752 0.0166807 0.001" pos="-0.0236888 -0.682469 0.493279" quat="0.963196 0.0975145 -0.190199 0.163001" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0445374 0.0188616 0.001" pos="-0.0646815 -0.641103 0.637628" quat="0.786365 0.607782 0.104044 0.0375026" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0443027 0.0183745 0.001" pos="-0.0166209 -0.522174 0.325518" quat="-0.954144 -0.192072 0.207777 0.0977066" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0714472 0.0223409 0.001" pos="0.105713 -0.5273 0.644798" quat="0.135928 0.214601 -0.145933 0.956124" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0552719 0.0192313 0.001" pos="0.107086 -0.54443 0.358191" quat="-0.281334 -0.106912 -0.243278 0.922083" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0535881 0.0204201 0.001" pos="0.1041 -0.653787 0.534904" quat="0.817849 0.508208 0.0134626 0.269569" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0588195 0.0291673 0.001" pos="0.0616902 -0.568544 0.494794" quat="0.272032 -0.00320936 -0.584371 0.764525" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0479945 0.0208757 0.001" pos="0.00640141 -0.428197 0.600873" quat="-0.131304 0.119696 -0.335824 0.925016" material="leaf"/>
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
    <body name="avocado" pos="0.046879 -0.384236 0.51626" quat="0.997499 0.0626841 -0.0326669 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176515 0.0176515 0.0258814" pos="0 0 -0.00146294" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164387 0.0164387 0.0254205" pos="0 0 0.00192387" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253444 -0.00033715 0.00199685 0.053667" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00033715 0.00199685 0.053667 -0.0013486 0.00798738 0.0819895" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0013486 0.00798738 0.0819895 -0.00303435 0.0179716 0.110312" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
