<mujoco model="family0-84">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0393572 -0.379095 0.680138" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.495741 -0.0257176 -0.438456 0.514966" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.480441 0.0937042 -0.585824 0.455679" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.371413 -0.00151014 -0.649419 0.369171" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.415714 -0.0561977 -0.572741 0.424236" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0526213 0.023 0.001" pos="0.0375997 -0.323312 0.537876" quat="0.70616 0.70616 0.0365857 0.0365857" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0577167 0.0204758 0.001" pos="-0.00827126 -0.577901 0.375419" quat="-0.794636 -0.511851 0.230869 0.230784" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0563602 0.0221125 0.001" pos="-0.079763 -0.376605 0.312956" quat="-0.869196 -0.318198 -0.0904867 0.367506" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0603462 0.0228281 0.001" pos="0.0213256 -0.528313 0.384887" quat="-0.739604 -0.626413 -0.104675 0.222793" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0833235 0.0360694 0.001" pos="-0.0376583 -0.685582 0.497971" quat="-0.9065 -0.358278 0.126621 0.184015" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0403083 0.0179468 0.001" pos="0.0569436 -0.368678 0.4998" quat="0.297001 0.288578 0.534572 0.736713" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0423137 0.0150965 0.001" pos="-0.0611414 -0.317294 0.612835" quat="-0.553809 -0.109954 -0.00451474 0.82534" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0943238 0.0418171 0.001" pos="-0.0056078 -0.326366 0.482601" quat="-0.426837 -0.319117 0.53849 0.652689" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0456509 0.0194246 0.001" pos="0.0606498 -0.690501 0.606168" quat="0.013097 -0.0642934 -0.462195 0.884348" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0695614 0.022604 0.001" pos="0.0775648 -0.460346 0.549024" quat="0.502503 0.363598 0.291206 0.728345" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0853309 0.0381444 0.001" pos="0.06962 -0.577202 0.651414" quat="-0.87472 -0.0154539 0.0665946 0.479782" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0979798 0.0382185 0.001" pos="0.105597 -0.665821 0.350473" quat="0.156467 0.290971 0.425434 0.842532" material="leaf"/>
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
    <body name="avocado" pos="0.0337817 -0.378523 0.589664" quat="0.999721 0.022866 -0.00589321 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213728 0.0213728 0.0237329" pos="0 0 -0.00682161" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0152448 0.0152448 0.0215836" pos="0 0 0.00897088" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0285545 0.000737931 0.00039598 0.0491475" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000737931 0.00039598 0.0491475 0.00295172 0.00158392 0.0697405" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00295172 0.00158392 0.0697405 0.00664138 0.00356382 0.0903335" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
