<mujoco model="family0-89">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0624579 -0.351187 0.696522" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.3339 -0.0042391 -0.649385 0.370292" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.380952 0.0941342 -0.642654 0.407777" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.334681 -0.00953951 -0.472745 0.35391" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.433865 0.0786941 -0.56724 0.501722" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.467471 -0.0414111 -0.551762 0.453626" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0526482 0.023 0.001" pos="-0.0343361 -0.321917 0.56259" quat="0.706202 0.706202 0.0357509 0.0357509" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0629316 0.0252394 0.001" pos="-0.0743213 -0.424111 0.373217" quat="-0.252207 -0.188411 0.642874 0.698288" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0694452 0.0287081 0.001" pos="-0.0651845 -0.604306 0.6299" quat="0.819144 0.339663 -0.0961161 0.452099" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.081248 0.0272406 0.001" pos="0.0468141 -0.427647 0.344577" quat="-0.326367 0.106383 -0.509969 0.788732" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0578936 0.02038 0.001" pos="-0.0803594 -0.384255 0.304391" quat="0.656652 -0.0313377 0.180687 0.731558" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0569233 0.0203385 0.001" pos="0.00290356 -0.677761 0.505887" quat="0.563391 0.541109 0.361561 0.508984" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0513539 0.0236106 0.001" pos="-0.00699563 -0.437597 0.377799" quat="-0.812051 0.376329 -0.116871 0.430455" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0670285 0.0231269 0.001" pos="-0.0589005 -0.488047 0.540657" quat="-0.904676 -0.337026 0.0258025 0.25944" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0878908 0.0384006 0.001" pos="-0.0890378 -0.54465 0.600599" quat="-0.742116 0.601522 0.0698778 0.287319" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0566205 0.0206495 0.001" pos="0.0227425 -0.39217 0.307895" quat="-0.65886 0.525646 -0.434508 0.317494" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0868784 0.0357127 0.001" pos="0.0991373 -0.569491 0.334076" quat="-0.987102 0.127242 -0.0823866 0.0514983" material="leaf"/>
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
    <body name="avocado" pos="-0.0255384 -0.371797 0.599173" quat="0.99011 -0.10574 -0.0921985 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224294 0.0224294 0.0339464" pos="0 0 -0.00169387" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0210604 0.0210604 0.0334127" pos="0 0 0.00222756" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0336402 -0.00201298 -0.000106098 0.0572843" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00201298 -0.000106098 0.0572843 -0.00805191 -0.00042439 0.0809284" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00805191 -0.00042439 0.0809284 -0.0181168 -0.000954878 0.104572" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
