<mujoco model="family0-15">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0312449 -0.398738 0.720299" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.437625 0.0343355 -0.632825 0.439052" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.459356 0.00950547 -0.434073 0.473808" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.3968 -0.0318041 -0.587689 0.408203" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0536723 0.023 0.001" pos="-0.0314916 -0.343667 0.547894" quat="0.706362 0.706362 -0.0324401 -0.0324401" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0508236 0.0178338 0.001" pos="-0.0236341 -0.596569 0.334838" quat="-0.732001 -0.469132 0.119302 0.479434" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0469068 0.0228909 0.001" pos="0.0586599 -0.310282 0.571292" quat="-0.876084 0.0740816 -0.07198 0.470964" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0466316 0.0232388 0.001" pos="-0.0838091 -0.612943 0.557359" quat="0.927882 -0.275475 -0.251094 -0.0100065" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0532299 0.0165073 0.001" pos="0.00217304 -0.481811 0.404239" quat="-0.633864 0.544467 -0.104397 0.539327" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0632683 0.019709 0.001" pos="0.0819662 -0.411784 0.570081" quat="-0.577384 0.05458 0.315082 0.751247" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0830727 0.0361011 0.001" pos="-0.0431895 -0.485306 0.343803" quat="-0.0193878 -0.288406 -0.554025 0.780706" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0536615 0.0232154 0.001" pos="0.0463955 -0.423035 0.507075" quat="0.93585 0.122802 -0.0248105 0.329378" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0508595 0.0168585 0.001" pos="-0.0189013 -0.612334 0.56085" quat="-0.292703 0.287674 -0.485471 0.771936" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0405032 0.0149944 0.001" pos="-0.0375423 -0.660562 0.628979" quat="0.726416 0.498459 0.282931 0.379221" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0823007 0.0336102 0.001" pos="0.0514753 -0.55593 0.367195" quat="-0.630233 0.13949 -0.480208 0.593927" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0737256 0.0301231 0.001" pos="-0.0260253 -0.513385 0.505001" quat="-0.207955 0.0289518 -0.326497 0.921583" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0971761 0.0302042 0.001" pos="0.0136259 -0.651256 0.569738" quat="-0.765901 0.102158 -0.255514 0.581096" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0448949 0.0163557 0.001" pos="-0.0832924 -0.312366 0.502354" quat="-0.779217 -0.583613 -0.135448 0.184039" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.13211 -0.347652 0.3" quat="0.927015 0 0 -0.375024" material="board"/>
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
    <body name="avocado" pos="-0.0221105 -0.387652 0.592373" quat="0.998867 -0.0193848 -0.0434519 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196866 0.0196866 0.028961" pos="0 0 -0.00116742" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018707 0.018707 0.0285932" pos="0 0 0.00153524" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0281284 0.00022067 -0.00178303 0.0613223" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00022067 -0.00178303 0.0613223 0.00088268 -0.00713212 0.0945161" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00088268 -0.00713212 0.0945161 0.00198603 -0.0160473 0.12771" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
