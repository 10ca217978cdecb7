<mujoco model="family0-70">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.054045 -0.375248 0.629046" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.346833 -0.0417866 -0.408507 0.334035" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.330296 0.0711885 -0.605601 0.288415" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.41362 -0.0158645 -0.497744 0.460403" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.586337 0.0862044 -0.633786 0.561843" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.617723 0.093238 -0.619148 0.683638" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.544765 -0.0250018 -0.492994 0.56416" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0514715 0.023 0.001" pos="0.0330512 -0.329467 0.492714" quat="0.706905 0.706905 0.0168913 0.0168913" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0580769 0.0225402 0.001" pos="-0.00751573 -0.355283 0.35301" quat="0.505464 -0.513624 -0.421149 0.550755" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0864201 0.0416307 0.001" pos="0.0990967 -0.587621 0.498353" quat="-0.600382 0.156098 0.0674402 0.781426" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0644119 0.0298445 0.001" pos="-0.00441104 -0.48222 0.458816" quat="-0.602662 -0.00439407 0.299732 0.739554" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0469029 0.0168122 0.001" pos="0.00430524 -0.574375 0.583266" quat="-0.440425 0.153134 -0.450148 0.76154" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.041875 0.0127725 0.001" pos="-0.0829695 -0.301576 0.545641" quat="0.975033 0.0610358 -0.153149 0.148764" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0877314 0.0335801 0.001" pos="0.108812 -0.691706 0.628401" quat="-0.0993207 0.110463 -0.559881 0.815148" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0446608 0.0136683 0.001" pos="0.0298444 -0.446723 0.366792" quat="-0.99684 0.0320386 0.0209861 0.0695881" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0685103 0.0313656 0.001" pos="-0.0546987 -0.433248 0.381521" quat="-0.383723 0.270483 -0.601488 0.646381" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0855721 0.0332533 0.001" pos="-0.0276642 -0.676057 0.576692" quat="0.826587 -0.51787 0.125716 0.180999" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0557321 0.0211969 0.001" pos="-0.0338404 -0.681637 0.387385" quat="-0.30722 0.0402298 0.123239 0.942767" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.080918 0.0401614 0.001" pos="-0.000730024 -0.314305 0.457314" quat="-0.197835 -0.192607 -0.314415 0.908244" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0891487 0.030929 0.001" pos="-0.0652511 -0.592481 0.463291" quat="0.412441 -0.215442 0.0960849 0.879912" material="leaf"/>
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
    <body name="avocado" pos="0.0365149 -0.378505 0.541842" quat="0.999877 0.00703578 -0.0140308 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219803 0.0219803 0.0301441" pos="0 0 -0.00689921" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167229 0.0167229 0.0279703" pos="0 0 0.00907294" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0350433 0.0022188 0.000497796 0.0522365" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0022188 0.000497796 0.0522365 0.00887522 0.00199119 0.0694298" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00887522 0.00199119 0.0694298 0.0199692 0.00448017 0.0866231" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
