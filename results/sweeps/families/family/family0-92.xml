<mujoco model="family0-92">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0273175 -0.359483 0.660048" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.484449 -0.0399539 -0.59301 0.474092" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.545883 0.0803745 -0.594761 0.54416" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.317762 0.0291223 -0.443394 0.389521" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.415039 0.0612253 -0.510972 0.370837" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.416869 0.0135226 -0.390428 0.448258" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.569283 0.0500571 -0.428255 0.529968" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0590716 0.023 0.001" pos="0.0228744 -0.311038 0.551451" quat="0.706176 0.706176 -0.036274 -0.036274" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0496048 0.0188045 0.001" pos="-0.0807307 -0.444993 0.536117" quat="0.208961 -0.12681 0.641998 0.7267" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0688963 0.0288398 0.001" pos="-0.0675626 -0.687681 0.367355" quat="-0.679061 -0.488436 0.157111 0.524998" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0837397 0.0414824 0.001" pos="0.0530349 -0.522872 0.557873" quat="-0.918727 0.208873 0.0465977 0.331877" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.065028 0.0279576 0.001" pos="-0.0459772 -0.331667 0.350472" quat="0.588526 -0.0675923 -0.0917383 0.800408" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0767343 0.0365373 0.001" pos="0.011676 -0.510142 0.583767" quat="-0.834915 0.413544 -0.000466275 0.363179" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0557126 0.0245034 0.001" pos="0.0677512 -0.482664 0.634042" quat="0.598835 -0.181534 -0.416079 0.659788" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0996823 0.0404425 0.001" pos="-0.00514958 -0.508945 0.348217" quat="0.89292 0.273568 0.300196 0.19426" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0806011 0.0330192 0.001" pos="-0.0215707 -0.690248 0.536258" quat="0.308437 -0.0504135 -0.428187 0.847927" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0689982 0.0223609 0.001" pos="0.0698373 -0.663439 0.403255" quat="-0.568029 -0.221038 0.516731 0.601228" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.052921 0.0255819 0.001" pos="-0.0713599 -0.439146 0.45273" quat="-0.769953 -0.126701 0.053008 0.623145" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0663238 0.0321448 0.001" pos="0.0454436 -0.395791 0.358962" quat="-0.651201 -0.148586 0.138992 0.731123" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0811201 -0.325029 0.3" quat="0.922332 0 0 -0.386397" material="board"/>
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
    <body name="avocado" pos="0.0288799 -0.365029 0.583778" quat="0.995335 -0.0270788 0.0926003 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218462 0.0218462 0.0241579" pos="0 0 -0.00258385" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0191354 0.0191354 0.0233438" pos="0 0 0.00339794" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0247417 -0.00173587 0.000159365 0.0414483" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00173587 0.000159365 0.0414483 -0.0069435 0.000637462 0.058155" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0069435 0.000637462 0.058155 -0.0156229 0.00143429 0.0748616" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
