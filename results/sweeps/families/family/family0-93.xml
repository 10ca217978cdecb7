<mujoco model="family0-93">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0352162 -0.365074 0.665078" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.370424 -0.059854 -0.468318 0.327401" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.315848 -0.0681521 -0.603642 0.35866" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.548671 -0.0554568 -0.426661 0.606704" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0487772 0.023 0.001" pos="-0.0328539 -0.328783 0.502121" quat="0.706661 0.706661 -0.0250965 -0.0250965" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0968959 0.0473561 0.001" pos="-0.0619695 -0.465359 0.441943" quat="-0.178495 0.233617 -0.282771 0.913019" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0723819 0.0324924 0.001" pos="-0.0659206 -0.357904 0.444008" quat="-0.907378 0.390268 -0.117969 0.102172" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0703648 0.0298521 0.001" pos="-0.0861548 -0.487384 0.32573" quat="0.653955 0.254674 0.380078 0.602515" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0856925 0.0382391 0.001" pos="0.00434047 -0.462925 0.352679" quat="0.762837 -0.467877 -0.411124 0.173632" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0707961 0.0293087 0.001" pos="0.0608228 -0.618421 0.645736" quat="-0.41133 0.469535 -0.269695 0.733219" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0713746 0.029909 0.001" pos="0.0801119 -0.329213 0.32567" quat="-0.535421 0.0370412 -0.325241 0.778569" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0985114 0.0433698 0.001" pos="0.033443 -0.599934 0.649649" quat="0.401933 0.318778 0.156252 0.844047" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0404414 0.0137963 0.001" pos="0.0690949 -0.534345 0.570189" quat="0.539904 0.00264957 -0.366069 0.757951" material="leaf"/>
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
    <geom name="spare_18" type="sphere" size="0.001" pos="68 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0275959 -0.378513 0.545162" quat="0.99989 -0.00697136 0.013059 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221415 0.0221415 0.0354418" pos="0 0 -0.00297229" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0199413 0.0199413 0.0345054" pos="0 0 0.00390876" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0364141 -0.00119464 0.00130752 0.0642265" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00119464 0.00130752 0.0642265 -0.00477855 0.00523008 0.0920389" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00477855 0.00523008 0.0920389 -0.0107517 0.0117677 0.119851" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
