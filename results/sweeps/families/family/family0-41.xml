<mujoco model="family0-41">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0359843 -0.320152 0.662461" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.528342 -0.0395853 -0.610972 0.552338" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.57888 0.0905332 -0.418608 0.557469" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.593587 -0.0425096 -0.495074 0.645872" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.054813 0.023 0.001" pos="0.0149395 -0.305233 0.527525" quat="0.706254 0.706254 0.0347073 0.0347073" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0500551 0.0184821 0.001" pos="-0.00927228 -0.450322 0.527026" quat="0.948925 0.137992 -0.0950341 0.267334" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0725142 0.0284064 0.001" pos="-0.0139246 -0.687663 0.499401" quat="-0.597115 -0.592553 0.129474 0.524948" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0768846 0.0370642 0.001" pos="0.104743 -0.640227 0.613436" quat="-0.660764 -0.233272 0.344516 0.624727" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0495375 0.0171322 0.001" pos="-0.0336893 -0.500855 0.476149" quat="0.768225 -0.609229 -0.179078 -0.081246" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.081812 0.0362052 0.001" pos="-0.0713149 -0.42076 0.611432" quat="0.298927 0.271978 0.313558 0.859274" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0803587 0.0305548 0.001" pos="-0.0180486 -0.331186 0.46457" quat="-0.24654 -0.171946 -0.159879 0.940261" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0432913 0.0144487 0.001" pos="0.0625694 -0.364444 0.422723" quat="0.590095 -0.221068 -0.268563 0.728555" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0817853 0.0318783 0.001" pos="-0.0159245 -0.693132 0.449095" quat="0.768577 -0.256606 -0.4109 0.417856" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0692654 0.0299269 0.001" pos="0.0836654 -0.623736 0.354325" quat="0.143929 0.0310664 0.181545 0.972297" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0634803 0.0206657 0.001" pos="0.00666553 -0.317258 0.354475" quat="0.674129 0.454065 0.261735 0.520452" material="leaf"/>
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
    <body name="avocado" pos="0.0107462 -0.355565 0.568913" quat="0.993988 -0.104138 0.033809 0">
      <geom name="avocado_body" type="ellipsoid" size="0.01853 0.01853 0.0229307" pos="0 0 -0.00103824" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174992 0.0174992 0.0226036" pos="0 0 0.00136535" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0219689 0.0020715 0.00167783 0.0480903" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0020715 0.00167783 0.0480903 0.008286 0.00671133 0.0742116" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.008286 0.00671133 0.0742116 0.0186435 0.0151005 0.100333" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
