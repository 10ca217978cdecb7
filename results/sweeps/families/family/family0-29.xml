<mujoco model="family0-29">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0277063 -0.305833 0.681106" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.408418 -0.00858036 -0.484046 0.40835" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.589742 0.0627686 -0.50274 0.625408" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.528097 0.0389537 -0.574715 0.548389" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.394572 -0.0289293 -0.477781 0.400127" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.569044 -0.0403885 -0.601749 0.631498" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0578573 0.023 0.001" pos="-0.0166973 -0.289075 0.570936" quat="0.707068 0.707068 0.00742006 0.00742006" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0865328 0.0329444 0.001" pos="0.0173359 -0.486632 0.365673" quat="-0.36243 -0.146315 0.505392 0.769296" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0715223 0.0357483 0.001" pos="0.0953501 -0.485112 0.374184" quat="0.600472 0.114812 0.352391 0.70857" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0972108 0.0401188 0.001" pos="0.0881026 -0.621873 0.55662" quat="-0.910079 -0.200248 0.171017 0.320014" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0623083 0.0202844 0.001" pos="-0.0629556 -0.609469 0.386364" quat="0.789227 -0.196314 -0.318925 0.486692" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0492512 0.0180404 0.001" pos="-0.0782458 -0.632082 0.388948" quat="0.60116 0.0338604 -0.188098 0.775938" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0549668 0.0271027 0.001" pos="0.0615646 -0.413805 0.421198" quat="-0.362696 -0.342361 0.250673 0.829701" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0431041 0.0177497 0.001" pos="-0.0840386 -0.452992 0.613472" quat="0.875237 0.415357 -0.0687 0.238158" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0695298 0.0282499 0.001" pos="-0.0601503 -0.568777 0.398162" quat="0.610834 -0.212441 -0.397308 0.651074" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.097227 0.0423894 0.001" pos="-0.0799303 -0.376915 0.357787" quat="0.430679 -0.1565 -0.0357921 0.888112" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.041182 0.0162851 0.001" pos="-0.0518415 -0.57361 0.368948" quat="-0.614931 0.322938 -0.12195 0.709013" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0679821 0.027598 0.001" pos="0.0761171 -0.409632 0.554308" quat="0.865034 0.277199 -0.0698889 0.412302" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0650865 0.0217596 0.001" pos="-0.0160875 -0.541015 0.452958" quat="0.735984 0.139315 0.332302 0.573144" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0486862 0.018536 0.001" pos="-0.080961 -0.527205 0.315549" quat="0.712284 -0.155522 0.0671875 0.681138" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.048523 0.0203467 0.001" pos="-0.0183356 -0.622149 0.400601" quat="0.189437 0.039189 0.104008 0.975582" material="leaf"/>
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
    <body name="avocado" pos="-0.026143 -0.331721 0.608572" quat="0.997317 -0.0728424 -0.00724922 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018206 0.018206 0.0213158" pos="0 0 -0.00108107" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0170775 0.0170775 0.0209752" pos="0 0 0.00142168" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0203969 -5.41019e-05 0.00167474 0.0387784" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-5.41019e-05 0.00167474 0.0387784 -0.000216408 0.00669897 0.0571599" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000216408 0.00669897 0.0571599 -0.000486917 0.0150727 0.0755415" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
