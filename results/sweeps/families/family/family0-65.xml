<mujoco model="family0-65">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0278131 -0.385371 0.643986" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.566913 -0.0087079 -0.585573 0.56381" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.313024 -0.0335474 -0.461591 0.26969" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.508167 -0.0626714 -0.548741 0.48762" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.345093 -0.0216014 -0.64015 0.34578" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.451121 0.035725 -0.414058 0.410618" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0519094 0.023 0.001" pos="0.00547244 -0.328656 0.488334" quat="0.706423 0.706423 0.0310877 0.0310877" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0904093 0.0300599 0.001" pos="0.0229521 -0.304307 0.514286" quat="-0.407498 -0.155892 0.347449 0.830013" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0677473 0.024333 0.001" pos="-0.0403711 -0.566536 0.461727" quat="-0.223844 -0.0990032 -0.0129239 0.969497" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0527946 0.0172578 0.001" pos="-0.0754166 -0.592176 0.622107" quat="0.419248 -0.0603803 0.281265 0.86109" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0528406 0.0230392 0.001" pos="-0.0600204 -0.522173 0.474175" quat="-0.92435 -0.286189 -0.139931 0.20998" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.055139 0.0201234 0.001" pos="0.00389581 -0.355999 0.439658" quat="0.796793 -0.529256 -0.265727 0.119996" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0620673 0.0210795 0.001" pos="0.0175462 -0.591995 0.416794" quat="0.246166 0.0846151 0.673133 0.692195" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0529715 0.0179658 0.001" pos="0.0189908 -0.459404 0.304785" quat="-0.610304 0.4031 -0.106922 0.673504" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0774312 0.0356616 0.001" pos="0.0682182 -0.671515 0.462635" quat="-0.550316 -0.520053 0.187534 0.625723" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0405978 0.0142308 0.001" pos="0.0385245 -0.309246 0.649598" quat="0.833976 0.4711 0.164955 0.235241" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0567022 0.0189398 0.001" pos="0.101266 -0.653038 0.369577" quat="-0.52373 -0.251403 0.255336 0.772856" material="leaf"/>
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
    <body name="avocado" pos="-0.000495049 -0.384404 0.528435" quat="0.995277 -0.0497651 0.0833471 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204823 0.0204823 0.0234312" pos="0 0 -0.00846602" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0135007 0.0135007 0.0207638" pos="0 0 0.0111334" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0298972 0.000972465 -0.00140482 0.059256" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000972465 -0.00140482 0.059256 0.00388986 -0.00561929 0.0886149" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00388986 -0.00561929 0.0886149 0.00875219 -0.0126434 0.117974" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
