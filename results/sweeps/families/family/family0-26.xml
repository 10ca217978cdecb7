<mujoco model="family0-26">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.010574 -0.365157 0.724691" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.497822 0.074768 -0.643462 0.50046" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.372017 -0.0157353 -0.600924 0.337601" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.397718 0.0990815 -0.472341 0.424435" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.556051 0.0359104 -0.540779 0.573176" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.315496 0.053853 -0.572839 0.373808" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.432069 0.042704 -0.549161 0.402275" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0478681 0.023 0.001" pos="-0.00151908 -0.306549 0.569127" quat="0.705442 0.705442 0.0484924 0.0484924" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0748929 0.0345552 0.001" pos="-0.0139559 -0.495689 0.502293" quat="0.233145 -0.16472 -0.562064 0.77627" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.050646 0.0205531 0.001" pos="0.0853158 -0.430789 0.420141" quat="0.851379 0.0281447 0.0957301 0.514973" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0529219 0.0205906 0.001" pos="0.00796378 -0.478145 0.65945" quat="0.962683 0.150344 -0.12953 0.184009" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0717902 0.0280179 0.001" pos="0.0951996 -0.436939 0.471397" quat="0.499834 -0.0169499 -0.133402 0.855618" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.081502 0.0314724 0.001" pos="0.0741051 -0.352705 0.421647" quat="0.710977 -0.113048 -0.418627 0.553609" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0453023 0.0161825 0.001" pos="0.042059 -0.395019 0.550166" quat="-0.346502 -0.427459 0.486996 0.67827" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0658885 0.0259003 0.001" pos="-0.00157977 -0.479137 0.481356" quat="-0.676064 -0.654547 -0.011861 0.338178" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0880161 0.0379875 0.001" pos="-0.0670785 -0.527795 0.549334" quat="0.0490258 0.189962 -0.101792 0.975269" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0480563 0.0175869 0.001" pos="-0.0405178 -0.387661 0.503215" quat="0.834146 -0.476656 -0.155903 0.229553" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0406985 0.0180385 0.001" pos="0.0531779 -0.477797 0.649588" quat="0.792472 0.0139486 0.292636 0.534938" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0433055 0.0166915 0.001" pos="0.0191431 -0.579054 0.482639" quat="-0.293774 0.0399921 0.513295 0.805373" material="leaf"/>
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
    <body name="avocado" pos="-0.010816 -0.351468 0.604108" quat="0.999453 0.0218408 0.0248505 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0181042 0.0181042 0.0250914" pos="0 0 -0.00678137" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131574 0.0131574 0.0229548" pos="0 0 0.00891797" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0298728 -0.000640319 -0.000934671 0.0602246" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000640319 -0.000934671 0.0602246 -0.00256128 -0.00373868 0.0905764" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00256128 -0.00373868 0.0905764 -0.00576287 -0.00841204 0.120928" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
