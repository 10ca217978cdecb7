<mujoco model="family0-20">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0130333 -0.366677 0.621862" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.515276 -0.00937764 -0.620514 0.588092" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.418538 -0.0575093 -0.517486 0.395434" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.556241 0.044329 -0.500021 0.508251" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0501137 0.023 0.001" pos="0.040017 -0.321012 0.508823" quat="0.704425 0.704425 0.0615294 0.0615294" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0904678 0.0305436 0.001" pos="-0.000710964 -0.665528 0.45696" quat="0.532294 -0.146033 -0.592643 0.58661" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0729057 0.0318605 0.001" pos="-0.022222 -0.524248 0.473271" quat="0.265215 -0.289227 -0.144368 0.908387" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0450522 0.0171807 0.001" pos="-0.0857494 -0.499642 0.612888" quat="-0.905308 -0.290803 0.241397 0.193853" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0933685 0.0414969 0.001" pos="0.0521251 -0.696913 0.456872" quat="0.436388 0.106367 0.145481 0.881526" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0842094 0.0420494 0.001" pos="0.0827297 -0.480541 0.607569" quat="0.467862 0.100172 0.16778 0.861928" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0567228 0.0240007 0.001" pos="-0.0870239 -0.484335 0.469223" quat="-0.560657 -0.311847 0.482681 0.596183" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0791729 0.0258421 0.001" pos="0.00300581 -0.41517 0.364617" quat="-0.630837 0.487459 -0.197518 0.570452" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.091903 0.0340667 0.001" pos="0.094989 -0.504345 0.628764" quat="-0.571128 -0.33573 0.594131 0.456187" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0440828 0.0157005 0.001" pos="-0.0393228 -0.384406 0.439331" quat="0.866456 0.112256 -0.0646824 0.482149" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0743238 0.0274093 0.001" pos="-0.0596028 -0.458132 0.357899" quat="-0.640815 -0.340891 0.319138 0.609344" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0816216 0.0396313 0.001" pos="-0.0196314 -0.538018 0.398295" quat="0.97294 0.0588831 -0.0296723 0.221451" material="leaf"/>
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
    <body name="avocado" pos="0.0389737 -0.376288 0.545284" quat="0.985992 -0.0680794 -0.152268 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188863 0.0188863 0.0197848" pos="0 0 -0.00612349" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131537 0.0131537 0.0178555" pos="0 0 0.0080528" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239083 -0.000171586 -0.000144108 0.043071" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000171586 -0.000144108 0.043071 -0.000686344 -0.000576432 0.0622337" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000686344 -0.000576432 0.0622337 -0.00154427 -0.00129697 0.0813964" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
