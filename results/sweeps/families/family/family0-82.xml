<mujoco model="family0-82">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0578325 -0.343375 0.680144" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.574259 -0.0471416 -0.407254 0.542073" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.521481 0.0911336 -0.497875 0.560527" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.545605 -0.0365674 -0.650157 0.552384" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.485549 -0.0314227 -0.66686 0.54445" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0455002 0.023 0.001" pos="0.0544036 -0.293927 0.550442" quat="0.7063 0.7063 0.0337669 0.0337669" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0908489 0.0274633 0.001" pos="0.0832679 -0.611148 0.435845" quat="0.599281 0.301555 0.551405 0.495861" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0685099 0.0241535 0.001" pos="-0.0811368 -0.486904 0.552692" quat="0.492817 0.15216 0.49342 0.700368" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0988645 0.0384138 0.001" pos="-0.0894332 -0.64966 0.611992" quat="-0.716463 -0.234129 0.425764 0.500589" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0815737 0.0405443 0.001" pos="-0.00589835 -0.348216 0.465139" quat="0.446091 0.107772 0.335513 0.82269" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0643717 0.0246287 0.001" pos="0.0612746 -0.665795 0.376813" quat="0.840478 -0.343503 0.0339803 0.417669" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0518576 0.0162292 0.001" pos="0.0625873 -0.499215 0.386364" quat="0.206305 0.179771 -0.35251 0.894906" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0534668 0.0243027 0.001" pos="0.035964 -0.514719 0.497512" quat="-0.691169 0.0190918 0.167613 0.702728" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0545095 0.0208066 0.001" pos="-0.0727786 -0.372067 0.305117" quat="0.560921 -0.110936 -0.158454 0.804956" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0660576 0.0202306 0.001" pos="-0.0236279 -0.594667 0.325926" quat="0.906522 -0.294329 0.0791139 0.292112" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0840219 0.0280317 0.001" pos="0.105434 -0.381912 0.307554" quat="0.807744 -0.31787 -0.315288 0.383539" material="leaf"/>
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
    <body name="avocado" pos="0.0454791 -0.337002 0.576041" quat="0.999977 -0.00532326 -0.00419303 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224567 0.0224567 0.0274345" pos="0 0 -0.00417141" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0186503 0.0186503 0.0261203" pos="0 0 0.00548568" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0296059 0.00146953 -0.000831184 0.054378" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00146953 -0.000831184 0.054378 0.00587812 -0.00332474 0.07915" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00587812 -0.00332474 0.07915 0.0132258 -0.00748065 0.103922" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
