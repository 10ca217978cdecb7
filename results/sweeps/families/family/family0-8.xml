<mujoco model="family0-8">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0179847 -0.427911 0.709968" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.561199 -0.0555982 -0.420042 0.578664" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.537949 -0.0317283 -0.615362 0.59823" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.492068 -0.053413 -0.570239 0.553743" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0573697 0.023 0.001" pos="-0.031648 -0.329002 0.558238" quat="0.707077 0.707077 -0.006463 -0.006463" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0571423 0.0259179 0.001" pos="0.0996707 -0.57512 0.572333" quat="0.914527 -0.356265 0.152712 0.115734" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0464227 0.0191881 0.001" pos="0.0840184 -0.571001 0.474069" quat="0.868542 0.36228 0.280656 0.188734" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.04879 0.0151524 0.001" pos="-0.0412179 -0.675499 0.516657" quat="-0.720796 -0.470712 0.226378 0.455672" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0502814 0.0200581 0.001" pos="0.0588063 -0.619614 0.330532" quat="0.432648 0.129186 -0.112352 0.885157" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0813364 0.0355566 0.001" pos="0.0209499 -0.545019 0.571764" quat="-0.650947 0.378884 -0.38725 0.531744" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.099308 0.0437305 0.001" pos="0.0735867 -0.561791 0.549035" quat="-0.907127 -0.21275 -0.184407 0.312814" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0812132 0.0403087 0.001" pos="-0.0831693 -0.646695 0.599794" quat="-0.721288 -0.00984979 0.074599 0.688536" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0463992 0.0189943 0.001" pos="-0.0880265 -0.386474 0.438241" quat="0.329126 -0.226722 -0.623438 0.67201" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0449328 0.0191987 0.001" pos="-0.0570048 -0.484068 0.519567" quat="-0.871088 -0.0788106 -0.0781757 0.478418" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0979896 0.0361008 0.001" pos="0.0912239 -0.418816 0.37442" quat="-0.766707 -0.369685 0.202527 0.484227" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0593783 0.0286516 0.001" pos="0.0941845 -0.338911 0.589657" quat="0.870784 0.137512 0.20363 0.425864" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.062142 0.0291725 0.001" pos="0.0596362 -0.679865 0.396791" quat="0.951325 -0.239587 -0.189287 -0.0418149" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0727152 0.0250463 0.001" pos="0.0333147 -0.325696 0.322175" quat="-0.496752 0.335947 -0.208042 0.77272" material="leaf"/>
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
    <body name="avocado" pos="-0.0283851 -0.375821 0.596055" quat="0.986872 0.153538 0.0500931 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192505 0.0192505 0.0299534" pos="0 0 -0.00391762" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0163911 0.0163911 0.0287191" pos="0 0 0.00515194" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0318711 -0.000190647 -0.00166146 0.0628422" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000190647 -0.00166146 0.0628422 -0.00076259 -0.00664583 0.0938133" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00076259 -0.00664583 0.0938133 -0.00171583 -0.0149531 0.124784" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
