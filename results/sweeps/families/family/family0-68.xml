<mujoco model="family0-68">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0437201 -0.38254 0.668086" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.600244 -0.0532451 -0.538196 0.609345" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.578126 -0.0156302 -0.62699 0.54836" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.59923 0.0245563 -0.67613 0.617841" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.550956 0.0409887 -0.541023 0.582345" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.486505 -0.0620506 -0.39784 0.453418" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.39068 -0.0555374 -0.524228 0.433259" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0494411 0.023 0.001" pos="0.00589464 -0.296771 0.516926" quat="0.705834 0.705834 -0.0424114 -0.0424114" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0539519 0.0220786 0.001" pos="-0.0379471 -0.491546 0.534866" quat="0.3564 -0.0586616 0.545944 0.755965" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0844662 0.0373057 0.001" pos="0.00729463 -0.452203 0.484159" quat="0.85568 -0.493539 -0.155234 -0.0115737" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0837632 0.0272418 0.001" pos="-0.059746 -0.576814 0.470215" quat="0.237829 -0.155311 -0.464627 0.838712" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0892457 0.0325687 0.001" pos="0.0406452 -0.577118 0.621302" quat="0.845835 0.478853 0.234862 0.0101299" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0978023 0.0360303 0.001" pos="0.0441771 -0.414607 0.350929" quat="-0.199423 0.0526654 0.260286 0.943243" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.044537 0.0187196 0.001" pos="-0.0683964 -0.535855 0.50222" quat="0.710652 0.0931165 0.119594 0.687023" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0835872 0.0301881 0.001" pos="0.076192 -0.59503 0.300756" quat="-0.154133 -0.00722283 0.17463 0.972468" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0923383 0.0428639 0.001" pos="0.101536 -0.627165 0.429677" quat="0.749346 0.65052 0.0452063 0.115156" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.058665 0.0244782 0.001" pos="0.0232622 -0.624919 0.569719" quat="-0.380612 0.367891 -0.429085 0.731899" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0620032 0.0288095 0.001" pos="-0.0119989 -0.623838 0.343291" quat="0.823941 -0.440724 -0.158818 0.318842" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0577848 0.0185706 0.001" pos="-0.0302819 -0.556318 0.437716" quat="0.130313 0.210381 0.596776 0.763294" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0625604 0.0208805 0.001" pos="-0.0012919 -0.661204 0.566027" quat="0.0241858 0.0425685 0.430212 0.901399" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0540809 0.0259959 0.001" pos="0.0114581 -0.335786 0.43932" quat="-0.740427 -0.264339 0.107308 0.608587" material="leaf"/>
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
    <body name="avocado" pos="0.0141142 -0.350115 0.559607" quat="0.991556 0.117452 0.0549659 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.018591 0.018591 0.017121" pos="0 0 -0.00539653" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0128691 0.0128691 0.0154207" pos="0 0 0.0070968" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0205175 0.00190931 -0.000653428 0.052215" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00190931 -0.000653428 0.052215 0.00763724 -0.00261371 0.0839125" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00763724 -0.00261371 0.0839125 0.0171838 -0.00588085 0.11561" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
