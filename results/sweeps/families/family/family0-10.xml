<mujoco model="family0-10">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0244638 -0.380568 0.652311" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.486106 0.0663622 -0.638346 0.446691" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.446747 -0.0241387 -0.67888 0.46394" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.419353 0.0789642 -0.579747 0.4555" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0505149 0.023 0.001" pos="0.0112829 -0.339016 0.501557" quat="0.706133 0.706133 -0.0370939 -0.0370939" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0449992 0.0148554 0.001" pos="-0.0723755 -0.679151 0.380173" quat="0.842649 -0.375284 -0.0920365 0.375011" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0547087 0.0168593 0.001" pos="-0.0891182 -0.686835 0.656419" quat="-0.376186 0.0874622 -0.143248 0.911216" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0625195 0.0251852 0.001" pos="0.0566664 -0.325207 0.442688" quat="0.702631 -0.228992 0.00836942 0.673649" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0884865 0.032424 0.001" pos="0.0454038 -0.694092 0.349822" quat="-0.163226 -0.229718 0.0323256 0.958928" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0714287 0.0232187 0.001" pos="-0.0844524 -0.617097 0.461243" quat="0.0789538 0.17068 0.281241 0.94103" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0557906 0.0183018 0.001" pos="-0.0161841 -0.501542 0.587641" quat="-0.837547 -0.505304 0.207078 -0.017358" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0874095 0.0430952 0.001" pos="0.00543445 -0.685859 0.567467" quat="0.956529 -0.220944 -0.177025 0.0699839" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0996057 0.0306357 0.001" pos="0.0433179 -0.339776 0.390583" quat="0.886802 0.298594 0.122297 0.330859" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0664815 0.0253469 0.001" pos="0.0952988 -0.361091 0.649385" quat="-0.279476 -0.0810939 0.565273 0.77187" material="leaf"/>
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
    <body name="avocado" pos="0.0152896 -0.388369 0.533008" quat="0.999694 0.0109597 -0.0221677 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223734 0.0223734 0.0216224" pos="0 0 -0.00631351" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158798 0.0158798 0.0196332" pos="0 0 0.0083027" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0259359 0.00160546 0.00115654 0.0568171" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00160546 0.00115654 0.0568171 0.00642184 0.00462617 0.0876983" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00642184 0.00462617 0.0876983 0.0144491 0.0104089 0.11858" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
