<mujoco model="family0-62">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.052124 -0.390388 0.643618" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.349439 0.0392172 -0.610888 0.309421" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.447835 0.0667354 -0.464158 0.4848" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.368829 0.0401742 -0.674298 0.441159" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.04804 0.023 0.001" pos="0.0402956 -0.292446 0.539381" quat="0.707103 0.707103 0.00237925 0.00237925" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0820599 0.0271582 0.001" pos="-0.0626568 -0.414806 0.577586" quat="0.343041 0.0605809 -0.220273 0.911116" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0952716 0.0317628 0.001" pos="-0.0667832 -0.484049 0.522673" quat="-0.969579 -0.107279 -0.205745 0.077952" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0551372 0.0272744 0.001" pos="0.0315217 -0.558691 0.558544" quat="0.796774 -0.527572 -0.0940201 0.279248" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0546899 0.0178752 0.001" pos="-0.0018813 -0.322432 0.645033" quat="0.29709 -0.431326 -0.521401 0.673674" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.071525 0.0324901 0.001" pos="-0.0463375 -0.580346 0.642039" quat="0.729506 -0.578693 -0.30156 0.204933" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0922785 0.0363905 0.001" pos="-0.00209139 -0.532626 0.636389" quat="-0.0266307 -0.255579 0.614936 0.745537" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0520235 0.0174786 0.001" pos="-0.0359361 -0.516278 0.544875" quat="0.377156 0.24055 0.43636 0.780692" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0756197 0.0230227 0.001" pos="0.050313 -0.537349 0.396123" quat="0.170135 -0.0178516 -0.372365 0.912184" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0838213 0.0397562 0.001" pos="-0.0866731 -0.580045 0.308378" quat="-0.225269 -0.24349 0.20089 0.921743" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0570434 0.0221408 0.001" pos="-0.01939 -0.454518 0.484013" quat="0.164031 0.0574826 -0.0298717 0.984326" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0550101 0.0272086 0.001" pos="-0.0754991 -0.369738 0.400277" quat="-0.705977 -0.599758 0.304836 0.221272" material="leaf"/>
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
    <body name="avocado" pos="0.0477285 -0.350688 0.560227" quat="0.988002 0.151314 0.0309282 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187655 0.0187655 0.0327323" pos="0 0 -0.000968691" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180728 0.0180728 0.0324271" pos="0 0 0.00127389" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.031701 -0.000120097 -0.00143409 0.0516512" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000120097 -0.00143409 0.0516512 -0.000480388 -0.00573635 0.0716014" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000480388 -0.00573635 0.0716014 -0.00108087 -0.0129068 0.0915516" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
