<mujoco model="family0-22">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0305892 -0.3653 0.649665" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.405285 -0.0317237 -0.623341 0.391824" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.533919 -0.0153541 -0.503937 0.555591" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.561114 0.0399586 -0.433465 0.582978" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.315871 -0.0146867 -0.597285 0.292925" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0495927 0.023 0.001" pos="-0.000626105 -0.27839 0.498819" quat="0.707077 0.707077 -0.0065136 -0.0065136" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0993531 0.03141 0.001" pos="-0.0311001 -0.553305 0.461794" quat="0.251694 0.2291 0.052107 0.938855" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0850051 0.0409942 0.001" pos="-0.0182334 -0.397208 0.653187" quat="-0.220652 0.0205172 -0.524489 0.822072" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0756331 0.0288434 0.001" pos="0.0985248 -0.622265 0.586365" quat="0.566297 0.15474 0.568209 0.57663" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.082205 0.0324031 0.001" pos="0.0884109 -0.658659 0.5492" quat="0.605698 -0.55522 -0.357521 0.443892" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0697078 0.0308668 0.001" pos="0.0538131 -0.305056 0.605847" quat="0.512072 -0.157658 -0.10711 0.837528" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0876373 0.0425947 0.001" pos="0.0658061 -0.558378 0.51684" quat="-0.527385 -0.252841 0.379721 0.716762" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0434769 0.020327 0.001" pos="-0.0120239 -0.513318 0.607826" quat="-0.66839 0.374478 -0.0204142 0.642342" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0893929 0.0414013 0.001" pos="0.0283792 -0.342618 0.308312" quat="-0.374631 -0.261352 0.576776 0.677257" material="leaf"/>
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
    <body name="avocado" pos="-0.00719424 -0.333878 0.528795" quat="0.998487 0.0495129 -0.0239275 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213954 0.0213954 0.0249227" pos="0 0 -0.00750878" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150338 0.0150338 0.0225569" pos="0 0 0.00987456" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0304315 -0.00194648 -0.00214016 0.0617421" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00194648 -0.00214016 0.0617421 -0.00778591 -0.00856065 0.0930527" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00778591 -0.00856065 0.0930527 -0.0175183 -0.0192615 0.124363" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
