<mujoco model="family0-16">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0156737 -0.32324 0.637212" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.558289 -0.0556016 -0.405938 0.561434" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.592668 -0.0649454 -0.384863 0.555244" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.538536 0.0485943 -0.45285 0.520342" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.539337 0.0123222 -0.665885 0.502016" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.389676 0.0725408 -0.552325 0.375302" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.471168 -0.0205606 -0.587577 0.446935" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0506526 0.023 0.001" pos="0.0132855 -0.284744 0.50625" quat="0.704109 0.704109 -0.0650431 -0.0650431" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0929401 0.0289645 0.001" pos="-0.0467759 -0.508635 0.40009" quat="-0.450642 -0.13063 0.583921 0.662491" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0678788 0.0291866 0.001" pos="0.00684087 -0.538759 0.312834" quat="0.472754 -0.168037 0.0438994 0.86391" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0996884 0.0331543 0.001" pos="-0.0575363 -0.476826 0.464519" quat="-0.421076 -0.0856944 -0.171139 0.886602" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.093348 0.0442867 0.001" pos="0.0594876 -0.501136 0.429852" quat="0.299733 -0.265055 -0.142743 0.905279" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0703086 0.0213228 0.001" pos="-0.0526765 -0.402051 0.529882" quat="-0.963183 -0.0653129 -0.235058 0.112964" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0605836 0.0250223 0.001" pos="-0.00367113 -0.595242 0.620399" quat="0.823474 0.359567 0.367509 0.239873" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0528941 0.0241289 0.001" pos="-0.0642262 -0.645899 0.536462" quat="0.920832 -0.223468 0.181506 0.263033" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0689251 0.0268655 0.001" pos="0.0833921 -0.646214 0.301904" quat="0.223406 -0.0660701 0.326365 0.916084" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0830014 0.026175 0.001" pos="0.0803318 -0.518436 0.633327" quat="-0.961128 -0.197381 -0.016104 0.192393" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0792882 0.0286367 0.001" pos="-0.0549051 -0.491505 0.379371" quat="-0.976188 -0.0959619 -0.192467 0.0283718" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0700766 0.0222705 0.001" pos="-0.0532863 -0.581823 0.60973" quat="-0.545389 0.368329 -0.455895 0.599204" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0660627 0.0277582 0.001" pos="0.0069114 -0.521789 0.510164" quat="-0.594306 0.143518 0.211394 0.762572" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0413805 0.0127126 0.001" pos="-0.00187652 -0.415181 0.628989" quat="-0.779159 0.622351 -0.02637 0.0699646" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.064164 0.0277664 0.001" pos="0.0420746 -0.661389 0.338212" quat="-0.803455 0.233411 0.0574136 0.544687" material="leaf"/>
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
    <body name="avocado" pos="0.0199717 -0.336226 0.545642" quat="0.998525 -0.0223535 0.0494812 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192331 0.0192331 0.0222556" pos="0 0 -0.00385187" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0155889 0.0155889 0.021042" pos="0 0 0.00506547" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0241074 -0.00148381 0.000988312 0.0464669" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00148381 0.000988312 0.0464669 -0.00593525 0.00395325 0.0688264" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00593525 0.00395325 0.0688264 -0.0133543 0.00889481 0.0911858" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
