<mujoco model="family0-38">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0143134 -0.337423 0.659744" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.464229 0.0484085 -0.471869 0.499166" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.377625 -0.0735475 -0.42898 0.377563" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.577103 0.0445442 -0.578469 0.568688" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0565555 0.023 0.001" pos="0.0297342 -0.3256 0.508236" quat="0.70589 0.70589 0.0414701 0.0414701" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0526034 0.0209924 0.001" pos="-0.025945 -0.59033 0.484794" quat="-0.131293 -0.161224 0.107832 0.972184" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0681655 0.0253801 0.001" pos="0.0382706 -0.654515 0.597064" quat="-0.178655 -0.187569 -0.0367422 0.965169" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0752751 0.0337299 0.001" pos="-0.0686055 -0.659897 0.62234" quat="0.862981 -0.149444 0.169853 0.451753" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0754659 0.0238111 0.001" pos="-0.0280268 -0.666385 0.362661" quat="-0.944108 0.146647 -0.268052 0.123705" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0971235 0.0355168 0.001" pos="-0.00834252 -0.622036 0.555395" quat="0.80599 -0.529086 -0.0467912 0.261264" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0553511 0.0170244 0.001" pos="0.0796313 -0.585426 0.516423" quat="-0.121728 0.0791122 0.494402 0.857024" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0689386 0.0330429 0.001" pos="-0.0299975 -0.670735 0.394738" quat="-0.839564 -0.141258 -0.0988017 0.515187" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0958919 0.0308194 0.001" pos="0.0217342 -0.546595 0.508714" quat="-0.927929 -0.320061 0.079803 0.173611" material="leaf"/>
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
    <body name="avocado" pos="0.027393 -0.37669 0.543857" quat="0.993398 -0.112753 0.0211523 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191861 0.0191861 0.0174161" pos="0 0 -0.00627214" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.012662 0.012662 0.01544" pos="0 0 0.00824829" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0216883 -0.00201393 0.00137454 0.0548203" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00201393 0.00137454 0.0548203 -0.00805572 0.00549815 0.0879523" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00805572 0.00549815 0.0879523 -0.0181254 0.0123708 0.121084" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
