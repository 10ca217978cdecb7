<mujoco model="family0-50">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00693944 -0.380742 0.612113" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.389328 -0.0455346 -0.385069 0.429459" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.43823 0.0921362 -0.421741 0.509131" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.504752 -0.0342618 -0.434266 0.561747" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0508457 0.023 0.001" pos="-8.35034e-05 -0.335765 0.496685" quat="0.70504 0.70504 0.0540235 0.0540235" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0802093 0.0385835 0.001" pos="-0.0205129 -0.312104 0.625255" quat="0.809206 0.37314 0.0904283 0.444719" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0619384 0.0259257 0.001" pos="-0.0370492 -0.63744 0.301873" quat="-0.324674 -0.260999 0.249094 0.87431" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0801693 0.0359584 0.001" pos="0.101907 -0.53602 0.374186" quat="-0.453097 0.119573 -0.46917 0.748522" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0649801 0.03249 0.001" pos="0.0542066 -0.667154 0.428025" quat="0.528789 0.184278 0.00925201 0.828456" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0927298 0.0388178 0.001" pos="0.016046 -0.485045 0.551377" quat="0.0477082 -0.280212 -0.50713 0.813649" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0841114 0.027803 0.001" pos="-0.0853287 -0.428557 0.378995" quat="-0.00229403 0.0374228 0.483334 0.874633" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0721605 0.0265547 0.001" pos="0.036725 -0.544823 0.643911" quat="0.719176 -0.189679 -0.255573 0.61765" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.05621 0.0185511 0.001" pos="0.091698 -0.422516 0.552195" quat="0.927075 0.18122 -0.169114 0.281232" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0675343 0.0237842 0.001" pos="0.0396397 -0.424733 0.429717" quat="0.660389 0.630224 0.184189 0.364387" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0547274 0.0178619 0.001" pos="-0.037809 -0.619441 0.486778" quat="0.462771 0.587553 0.334028 0.573629" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0427961 0.016427 0.001" pos="-0.0247055 -0.554167 0.591642" quat="-0.604449 -0.0611594 0.250556 0.753739" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0986391 0.0395359 0.001" pos="-0.0749791 -0.552853 0.544497" quat="-0.0718498 0.238993 -0.427313 0.868978" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0762594 0.0263632 0.001" pos="0.0422876 -0.604658 0.452776" quat="-0.363435 0.0352221 -0.375018 0.852077" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0493576 0.0192595 0.001" pos="0.0570498 -0.339377 0.477332" quat="-0.746014 0.266461 -0.385371 0.473233" material="leaf"/>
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
    <body name="avocado" pos="-0.00962769 -0.383877 0.525932" quat="0.992818 -0.0807265 0.0882898 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019404 0.019404 0.0270873" pos="0 0 -0.00378392" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0163496 0.0163496 0.0258951" pos="0 0 0.00497612" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0288712 -0.00138965 -0.00119544 0.0474767" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00138965 -0.00119544 0.0474767 -0.0055586 -0.00478176 0.0660823" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0055586 -0.00478176 0.0660823 -0.0125069 -0.010759 0.0846879" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
