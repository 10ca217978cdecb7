<mujoco model="family0-30">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.025785 -0.368252 0.614806" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.490736 -0.0186614 -0.418778 0.520259" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.533371 -0.0529285 -0.608406 0.536041" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.4956 -0.0480412 -0.445557 0.488021" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.5402 0.0394916 -0.653098 0.577757" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.555534 0.0994523 -0.578299 0.510197" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0454691 0.023 0.001" pos="-0.000478574 -0.305619 0.499268" quat="0.704001 0.704001 -0.0662052 -0.0662052" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0897754 0.0365589 0.001" pos="-0.00213523 -0.348899 0.325701" quat="-0.816122 -0.447721 0.104398 0.350131" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.098222 0.0354449 0.001" pos="0.0213789 -0.637395 0.372389" quat="0.983152 0.118715 0.0458015 0.13123" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0403579 0.013794 0.001" pos="0.0482337 -0.699765 0.368165" quat="-0.414018 0.105999 -0.436216 0.791877" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0882085 0.0306549 0.001" pos="0.0625089 -0.486649 0.529596" quat="0.878202 0.434246 0.00639457 0.200376" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0829095 0.0336104 0.001" pos="0.0135398 -0.376489 0.430072" quat="0.472999 -0.214119 -0.494795 0.696853" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0878444 0.0379617 0.001" pos="-0.0659317 -0.402642 0.339117" quat="0.577046 0.449661 0.380583 0.565668" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0774606 0.0329864 0.001" pos="-0.0800027 -0.415146 0.543877" quat="0.487804 -0.286123 -0.0125115 0.824636" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0538574 0.0217897 0.001" pos="0.0820656 -0.491311 0.398316" quat="-0.732893 0.371721 -0.466939 0.326587" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0730964 0.0280544 0.001" pos="0.0385739 -0.380538 0.376214" quat="-0.775391 -0.267867 0.42315 0.384655" material="leaf"/>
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
    <body name="avocado" pos="-0.00218137 -0.356436 0.538856" quat="0.998107 0.056861 -0.0234554 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189657 0.0189657 0.0239441" pos="0 0 -0.00337551" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0159563 0.0159563 0.0228806" pos="0 0 0.00443902" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253196 -0.00222112 -0.000339547 0.0428202" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00222112 -0.000339547 0.0428202 -0.00888447 -0.00135819 0.0603208" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00888447 -0.00135819 0.0603208 -0.0199901 -0.00305592 0.0778214" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
