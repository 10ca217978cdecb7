<mujoco model="family0-94">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0141108 -0.304824 0.625973" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.341806 0.0106524 -0.457447 0.417939" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.396929 -0.0223534 -0.553143 0.467466" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.452276 0.0488421 -0.467657 0.508971" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.472407 -0.0799449 -0.67003 0.494562" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.610194 0.0884546 -0.410459 0.634233" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0498296 0.023 0.001" pos="0.0201379 -0.281192 0.489224" quat="0.707093 0.707093 0.00440516 0.00440516" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0419297 0.0164458 0.001" pos="-0.0688136 -0.655214 0.514403" quat="-0.10296 0.0194084 0.533659 0.839184" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0473227 0.0153665 0.001" pos="-0.0382249 -0.502471 0.350175" quat="-0.681345 -0.347587 0.281039 0.579629" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0589942 0.0225944 0.001" pos="-0.0818236 -0.653022 0.416821" quat="0.518157 0.255614 -0.0296301 0.815657" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0927698 0.0325988 0.001" pos="-0.00146904 -0.542195 0.473532" quat="0.803705 0.0361052 -0.160702 0.571777" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.078819 0.0359107 0.001" pos="-0.035894 -0.374988 0.460862" quat="0.820041 0.252895 0.0414454 0.511722" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0914292 0.0322126 0.001" pos="0.103053 -0.369745 0.630777" quat="-0.719924 -0.668757 0.111249 0.148649" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0826796 0.0377747 0.001" pos="-0.0204293 -0.46459 0.485175" quat="-0.709996 -0.665668 0.0529373 0.223583" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.065945 0.0200464 0.001" pos="0.0921089 -0.491027 0.488331" quat="-0.912106 0.347943 -0.136619 0.168327" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0974115 0.0310489 0.001" pos="-0.0865431 -0.388753 0.426178" quat="-0.700057 -0.146455 0.0807788 0.694223" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0762066 0.0331586 0.001" pos="-0.0438781 -0.587518 0.63837" quat="-0.629858 -0.347006 0.276063 0.637695" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0944367 0.045742 0.001" pos="-0.0300677 -0.346104 0.601916" quat="0.778091 0.59346 0.202633 0.0363177" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0618438 0.028729 0.001" pos="0.0992065 -0.37549 0.475537" quat="0.961865 0.137075 0.215355 0.0982241" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0996875 0.0460009 0.001" pos="0.0980202 -0.433688 0.502462" quat="0.869675 0.468014 0.114618 0.107195" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0498403 0.0150663 0.001" pos="0.106316 -0.533093 0.450741" quat="0.381365 0.0741703 -0.344099 0.854784" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0841469 -0.294495 0.3" quat="0.925605 0 0 -0.378491" material="board"/>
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
    <body name="avocado" pos="0.0258531 -0.334495 0.535813" quat="0.997503 -0.0611083 0.0354065 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176187 0.0176187 0.0191761" pos="0 0 -0.00420652" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0135481 0.0135481 0.0178507" pos="0 0 0.00553187" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0213826 -0.00202331 0.00205648 0.0449379" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00202331 0.00205648 0.0449379 -0.00809323 0.00822594 0.0684932" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00809323 0.00822594 0.0684932 -0.0182098 0.0185084 0.0920485" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
