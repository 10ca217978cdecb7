<mujoco model="family0-76">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0594832 -0.381013 0.717242" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.575245 0.0174125 -0.477871 0.600865" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.478829 -0.0475082 -0.679901 0.4929" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.417527 0.0140875 -0.409294 0.477675" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.430504 0.072781 -0.50566 0.437573" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.348477 0.00823443 -0.678715 0.359975" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0452938 0.023 0.001" pos="0.0462008 -0.319172 0.581773" quat="0.704668 0.704668 0.058683 0.058683" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0893037 0.0425465 0.001" pos="-0.0231403 -0.33232 0.492446" quat="0.783221 0.170427 0.330254 0.498449" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.072713 0.0263969 0.001" pos="-0.00943111 -0.691655 0.362433" quat="-0.544691 0.06816 -0.472162 0.689731" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0664226 0.0216156 0.001" pos="0.0020992 -0.489286 0.605867" quat="0.942081 0.194384 0.179701 0.205927" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0923929 0.044642 0.001" pos="-0.0567018 -0.321443 0.385936" quat="0.251776 0.322771 0.214544 0.886791" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0441859 0.0172895 0.001" pos="0.0754841 -0.692692 0.52928" quat="-0.60982 -0.182308 -0.16014 0.754479" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0950151 0.0440975 0.001" pos="0.0163835 -0.697269 0.344254" quat="0.140838 0.132633 -0.164305 0.967252" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0606298 -0.338494 0.3" quat="0.928163 0 0 -0.372174" material="board"/>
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
    <geom name="spare_17" type="sphere" size="0.001" pos="67 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0493702 -0.378494 0.607119" quat="0.991617 -0.0257536 0.126623 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222092 0.0222092 0.0334864" pos="0 0 -0.00165798" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0208636 0.0208636 0.032964" pos="0 0 0.00218036" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0331444 -0.00198325 -0.000911888 0.0583818" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00198325 -0.000911888 0.0583818 -0.00793302 -0.00364755 0.0836192" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00793302 -0.00364755 0.0836192 -0.0178493 -0.00820699 0.108857" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
