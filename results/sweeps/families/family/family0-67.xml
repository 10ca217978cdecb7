<mujoco model="family0-67">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0226286 -0.354399 0.67289" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.443146 0.052027 -0.522268 0.427334" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.496013 -0.0634118 -0.416714 0.461643" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.608312 0.000931473 -0.390547 0.59701" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.352576 -0.0487144 -0.479026 0.351366" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.461105 -0.00776619 -0.460877 0.443874" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0565105 0.023 0.001" pos="-0.0270752 -0.315066 0.550326" quat="0.705972 0.705972 -0.040043 -0.040043" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0748166 0.0269212 0.001" pos="0.0255924 -0.681548 0.649812" quat="-0.709188 0.599746 -0.167672 0.33052" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0669702 0.0224562 0.001" pos="0.0933062 -0.627026 0.515902" quat="0.711307 -0.471392 -0.0479748 0.519162" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0839984 0.0416065 0.001" pos="0.0807236 -0.442504 0.586448" quat="-0.392244 0.241457 -0.053445 0.885995" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0744684 0.0279458 0.001" pos="0.100333 -0.379004 0.473497" quat="-0.903644 0.249179 -0.279042 0.208502" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.085373 0.0298623 0.001" pos="0.102692 -0.318986 0.517521" quat="-0.0589471 -0.0742484 0.39561 0.913512" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0778321 0.0386709 0.001" pos="-0.0444478 -0.47326 0.510563" quat="-0.761108 0.36853 -0.00212269 0.533757" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0416845 0.0135695 0.001" pos="-0.0794017 -0.369023 0.439462" quat="0.0819979 -0.0392725 -0.14046 0.985903" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0695211 0.0214641 0.001" pos="-0.0585065 -0.661281 0.516808" quat="-0.670823 0.204183 -0.383176 0.601234" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0854716 0.0313269 0.001" pos="0.0433927 -0.623516 0.558573" quat="0.56925 0.159413 0.410821 0.694095" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0440604 0.0218695 0.001" pos="-0.0549621 -0.350866 0.432185" quat="0.230756 -0.0641059 0.552112 0.798633" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.048228 0.0199807 0.001" pos="0.0660558 -0.486944 0.558091" quat="0.931854 -0.221877 0.0241815 0.286067" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0612241 0.0187199 0.001" pos="0.00818777 -0.571546 0.455575" quat="-0.728786 0.565007 -0.278532 0.268436" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0928808 0.0345969 0.001" pos="0.10957 -0.651544 0.571991" quat="-0.654444 0.507816 -0.0982658 0.551516" material="leaf"/>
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
    <body name="avocado" pos="-0.0268922 -0.370217 0.57996" quat="0.987691 -0.143955 0.061176 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223729 0.0223729 0.0319109" pos="0 0 -0.00685116" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0172945 0.0172945 0.0297523" pos="0 0 0.00900975" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0367621 -0.000808568 -0.00125981 0.0556401" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000808568 -0.00125981 0.0556401 -0.00323427 -0.00503926 0.0745181" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00323427 -0.00503926 0.0745181 -0.00727711 -0.0113383 0.0933961" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
