<mujoco model="family0-99">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.00255904 -0.359285 0.651221" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.470073 0.0632277 -0.679208 0.543989" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.597766 -0.0516814 -0.654145 0.620775" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.470599 0.0874834 -0.446934 0.478917" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.410323 0.0196868 -0.442561 0.383815" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0543144 0.023 0.001" pos="-0.0156272 -0.306633 0.502034" quat="0.7069 0.7069 -0.0171087 -0.0171087" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0554597 0.0259867 0.001" pos="0.0104649 -0.377814 0.388521" quat="-0.433928 -0.290941 0.458577 0.718865" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0459686 0.0200238 0.001" pos="-0.0790745 -0.647108 0.4325" quat="-0.789782 -0.182271 0.080924 0.580064" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0706246 0.0241088 0.001" pos="-0.0259461 -0.46765 0.412119" quat="0.0843838 -0.109309 -0.614602 0.776657" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0573481 0.0207816 0.001" pos="-0.0564791 -0.423177 0.489582" quat="-0.609887 -0.025445 -0.105223 0.78506" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0892959 0.029913 0.001" pos="0.0713776 -0.447907 0.509851" quat="0.855182 -0.0231049 0.0890932 0.51009" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0525027 0.0166842 0.001" pos="0.0729454 -0.569582 0.464516" quat="0.649317 -0.140996 0.199314 0.720265" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0706049 0.0352511 0.001" pos="0.0827146 -0.666354 0.5888" quat="-0.814142 -0.42017 0.326846 0.231951" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0664288 0.0323778 0.001" pos="0.0524958 -0.306149 0.309335" quat="0.642238 0.270408 0.476261 0.53627" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0547324 0.0272884 0.001" pos="-0.0337661 -0.597465 0.564557" quat="0.784152 -0.620223 -0.00300598 0.0204878" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0685865 0.0295692 0.001" pos="0.0740067 -0.591935 0.652984" quat="-0.821087 -0.557499 0.121247 -0.0175827" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0574184 0.0204017 0.001" pos="0.0388131 -0.45321 0.509437" quat="-0.953584 -0.142582 -0.150462 0.218426" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0496227 0.0186248 0.001" pos="0.033318 -0.481597 0.35962" quat="0.805932 -0.100961 -0.160164 0.560917" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.123544 -0.324258 0.3" quat="0.974833 0 0 -0.222938" material="board"/>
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
    <body name="avocado" pos="-0.0135436 -0.364258 0.544936" quat="0.996348 -0.0543338 0.0658721 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212512 0.0212512 0.0338667" pos="0 0 -0.000984617" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0204802 0.0204802 0.0335565" pos="0 0 0.00129484" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328513 0.000219559 -0.00074214 0.0576966" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000219559 -0.00074214 0.0576966 0.000878235 -0.00296856 0.0825419" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000878235 -0.00296856 0.0825419 0.00197603 -0.00667926 0.107387" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
