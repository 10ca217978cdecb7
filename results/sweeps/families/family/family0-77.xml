<mujoco model="family0-77">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0362124 -0.364986 0.663769" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.564058 0.0156836 -0.429974 0.601296" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.355881 -0.0461775 -0.565954 0.319321" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.423785 -0.024475 -0.448411 0.447024" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.417583 -0.0709052 -0.665143 0.418931" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0535043 0.023 0.001" pos="-0.00436319 -0.318251 0.504304" quat="0.704101 0.704101 0.0651327 0.0651327" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0591563 0.0209949 0.001" pos="-0.0427419 -0.525992 0.500993" quat="0.500246 -0.0124401 -0.0248388 0.865438" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0796089 0.0357216 0.001" pos="0.00337292 -0.645002 0.546418" quat="-0.328072 0.0559119 0.523306 0.78447" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0548566 0.0236477 0.001" pos="-0.026001 -0.547249 0.439689" quat="-0.391337 -0.277695 0.511463 0.712844" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0831217 0.0257886 0.001" pos="-0.0371395 -0.572461 0.330556" quat="0.762331 -0.183746 -0.0202495 0.620224" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0809358 0.0290834 0.001" pos="0.0662455 -0.52621 0.39521" quat="-0.119066 0.117692 0.106172 0.980153" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.094654 0.0466953 0.001" pos="-0.0576065 -0.558423 0.394797" quat="0.161687 0.361122 0.575323 0.715858" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0890326 0.0355718 0.001" pos="-0.0499357 -0.667662 0.518726" quat="-0.914534 -0.189389 -0.0549819 0.35318" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0764788 0.0325225 0.001" pos="0.0517924 -0.550039 0.595589" quat="0.626419 -0.239928 -0.365905 0.645095" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0969733 0.0445838 0.001" pos="-0.0270925 -0.344745 0.382061" quat="0.136906 -0.264721 -0.532786 0.792035" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0556084 0.0196125 0.001" pos="0.0578299 -0.326631 0.50835" quat="-0.265647 -0.229407 0.466221 0.81206" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0620949 0.0271363 0.001" pos="0.0513753 -0.580601 0.321463" quat="-0.764226 -0.304946 0.262546 0.50402" material="leaf"/>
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
    <body name="avocado" pos="-0.0135638 -0.37173 0.551782" quat="0.994128 -0.00888155 -0.107844 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184741 0.0184741 0.022053" pos="0 0 -0.00619619" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0132702 0.0132702 0.0201008" pos="0 0 0.00814841" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0262492 0.000211485 0.000524687 0.0556127" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000211485 0.000524687 0.0556127 0.00084594 0.00209875 0.0849762" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00084594 0.00209875 0.0849762 0.00190336 0.00472218 0.11434" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
