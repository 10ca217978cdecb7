<mujoco model="family0-37">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0247356 -0.391674 0.724079" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.474252 0.0922263 -0.470326 0.539628" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.52412 -0.0772867 -0.608462 0.555678" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.568442 0.0497851 -0.506563 0.533495" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.478846 -0.0180472 -0.514175 0.497749" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0519464 0.023 0.001" pos="0.0165223 -0.338779 0.582358" quat="0.706627 0.706627 0.0260533 0.0260533" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0498917 0.0203923 0.001" pos="-0.0190392 -0.383659 0.302578" quat="0.778633 0.592136 0.0454227 0.202587" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.083366 0.0366472 0.001" pos="0.0768582 -0.419972 0.62892" quat="0.954645 0.254459 0.151748 -0.0296067" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0560548 0.0208119 0.001" pos="0.0673526 -0.313196 0.580796" quat="-0.740277 0.314976 -0.21327 0.554344" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.099133 0.0371027 0.001" pos="-0.0236006 -0.562171 0.469869" quat="0.60852 0.260604 0.368237 0.652833" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0596327 0.0292233 0.001" pos="-0.0745499 -0.398743 0.622568" quat="-0.756927 -0.529076 0.370636 0.098838" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0773593 0.0324658 0.001" pos="-0.0266219 -0.324705 0.376129" quat="0.581088 -0.275464 -0.535738 0.547212" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0442895 0.0197789 0.001" pos="0.0941609 -0.660982 0.634568" quat="0.8366 -0.280006 0.0634022 0.466559" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0450228 0.0218791 0.001" pos="-0.0674996 -0.687313 0.337082" quat="-0.945424 -0.245051 -0.0900285 0.194984" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0879933 0.0420522 0.001" pos="-0.0747241 -0.518729 0.520121" quat="0.860903 0.435399 0.102016 0.242623" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0818176 0.0271844 0.001" pos="-0.0384669 -0.612121 0.650703" quat="0.718965 0.356517 0.209949 0.558486" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0551087 0.0274357 0.001" pos="0.10065 -0.476827 0.388462" quat="-0.950536 0.0183178 0.0251267 0.309053" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.100683 -0.338807 0.3" quat="0.952684 0 0 -0.303964" material="board"/>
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
    <body name="avocado" pos="0.00931691 -0.378807 0.604086" quat="0.993657 0.111606 -0.0137905 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182037 0.0182037 0.0244787" pos="0 0 -0.00092683" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173508 0.0173508 0.0241867" pos="0 0 0.00121885" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0234055 0.00208233 0.00155773 0.0554002" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00208233 0.00155773 0.0554002 0.00832933 0.00623093 0.0873948" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00832933 0.00623093 0.0873948 0.018741 0.0140196 0.119389" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
