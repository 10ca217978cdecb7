<mujoco model="family0-83">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.030496 -0.361957 0.697521" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.558674 -0.0250279 -0.585559 0.578831" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.418525 -0.0599936 -0.591514 0.498239" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.441558 0.0727064 -0.641639 0.449038" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0585018 0.023 0.001" pos="0.0206886 -0.299068 0.530229" quat="0.706812 0.706812 -0.020404 -0.020404" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0655345 0.023728 0.001" pos="0.109253 -0.496221 0.651631" quat="-0.772829 0.154586 -0.199322 0.582331" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0856614 0.0309031 0.001" pos="0.0872373 -0.448584 0.467786" quat="0.820245 -0.234101 -0.320595 0.411842" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.092462 0.0363379 0.001" pos="-0.050724 -0.567613 0.346468" quat="0.878126 -0.11356 -0.055176 0.46147" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.090297 0.037092 0.001" pos="0.00118147 -0.698996 0.416706" quat="-0.639774 0.344065 -0.324223 0.60596" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0676151 0.0237173 0.001" pos="-0.0707841 -0.609129 0.568564" quat="0.72202 0.313614 0.0296962 0.615996" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.088542 0.0282143 0.001" pos="-0.0890279 -0.311941 0.579893" quat="-0.459711 -0.00784857 -0.120264 0.879853" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0466891 0.022059 0.001" pos="-0.0076096 -0.530693 0.317225" quat="0.791276 0.585392 0.0146881 0.176022" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.089067 0.0342978 0.001" pos="0.0301911 -0.557424 0.348969" quat="-0.0831888 -0.0489617 0.539801 0.83624" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0867126 0.0317404 0.001" pos="0.0553428 -0.460485 0.646571" quat="0.195277 0.0966275 0.346179 0.912518" material="leaf"/>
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
    <body name="avocado" pos="0.0161881 -0.345656 0.580417" quat="0.998599 0.0470477 -0.024206 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194003 0.0194003 0.025661" pos="0 0 -0.00360522" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0163311 0.0163311 0.0245251" pos="0 0 0.00474111" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0272662 0.00222107 -0.000584155 0.0572737" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00222107 -0.000584155 0.0572737 0.00888429 -0.00233662 0.0872811" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00888429 -0.00233662 0.0872811 0.0199896 -0.0052574 0.117289" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
