<mujoco model="family0-2">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0105102 -0.339894 0.717041" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.327781 0.0475154 -0.443254 0.381676" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.403132 0.0633951 -0.612401 0.400232" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.433583 0.0174538 -0.646216 0.436487" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.047084 0.023 0.001" pos="0.0231155 -0.293655 0.545252" quat="0.70652 0.70652 0.0288117 0.0288117" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0456307 0.017261 0.001" pos="-0.0312151 -0.392939 0.505447" quat="0.967338 -0.10684 -0.0130305 0.229504" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0960261 0.0419452 0.001" pos="-0.00525251 -0.46548 0.344169" quat="-0.84036 -0.00113594 0.230606 0.490525" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0895574 0.036399 0.001" pos="-0.0819564 -0.415405 0.504849" quat="-0.756719 0.312193 0.0804108 0.568723" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0663537 0.0277144 0.001" pos="-0.0557957 -0.54333 0.571098" quat="0.880031 -0.254861 -0.223677 0.332504" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0690699 0.0331373 0.001" pos="-0.0518765 -0.35482 0.503189" quat="0.934002 -0.219458 -0.159031 0.232782" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0597937 0.0292233 0.001" pos="-0.0549181 -0.430081 0.430616" quat="0.614726 -0.527924 -0.387461 0.439639" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0407288 0.0180265 0.001" pos="0.0213671 -0.611019 0.500789" quat="-0.628535 -0.048471 0.174105 0.756493" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0636512 0.0317241 0.001" pos="-0.0752567 -0.601438 0.506776" quat="-0.94255 -0.16942 -0.135207 0.254194" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0829551 0.0398368 0.001" pos="0.049243 -0.645383 0.412534" quat="0.471964 0.118169 0.459482 0.743076" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0443595 0.0134666 0.001" pos="0.0269965 -0.509365 0.392214" quat="-0.0882578 -0.273407 0.597327 0.748772" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0539387 0.024259 0.001" pos="-0.0685046 -0.519164 0.442078" quat="-0.29199 0.336067 -0.483867 0.753441" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0424371 0.0143779 0.001" pos="-0.0194513 -0.492067 0.45362" quat="-0.824304 -0.514256 -0.0575212 0.229685" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0894401 0.0390082 0.001" pos="0.0744274 -0.543482 0.468042" quat="-0.846902 -0.184238 0.244935 0.434534" material="leaf"/>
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
    <body name="avocado" pos="0.0182279 -0.350693 0.600369" quat="0.99778 -0.0592281 -0.0304344 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178264 0.0178264 0.0215212" pos="0 0 -0.00880128" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0111814 0.0111814 0.0187482" pos="0 0 0.0115743" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0283225 -6.42883e-05 -0.000343874 0.058009" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-6.42883e-05 -0.000343874 0.058009 -0.000257153 -0.0013755 0.0876955" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000257153 -0.0013755 0.0876955 -0.000578594 -0.00309486 0.117382" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
