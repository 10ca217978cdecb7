<mujoco model="family0-64">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00384405 -0.331604 0.706361" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.549696 -0.0660896 -0.390218 0.547" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.410982 -0.0335567 -0.391088 0.368924" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.313716 0.013862 -0.640134 0.385266" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.61684 0.045889 -0.646586 0.603695" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.446602 0.0987877 -0.676674 0.398619" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0577409 0.023 0.001" pos="-0.00469379 -0.306266 0.594565" quat="0.705101 0.705101 -0.0532156 -0.0532156" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.089448 0.0291109 0.001" pos="0.0832601 -0.418471 0.619438" quat="0.584732 0.213056 0.0990341 0.776459" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0647777 0.0217297 0.001" pos="0.0264574 -0.667495 0.534754" quat="-0.614547 -0.620456 0.184018 0.451114" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0659325 0.0288277 0.001" pos="0.0706637 -0.423988 0.604559" quat="-0.680248 -0.186553 0.151495 0.692466" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0832772 0.0276885 0.001" pos="0.0357331 -0.506183 0.321516" quat="0.0422927 -0.0182282 -0.329196 0.943138" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0857699 0.030443 0.001" pos="-0.0737796 -0.318688 0.542493" quat="0.814002 0.23378 0.0692271 0.527215" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.096854 0.038521 0.001" pos="0.0529718 -0.41671 0.400798" quat="-0.547552 -0.280823 0.49545 0.613069" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0660091 0.0292852 0.001" pos="0.0348815 -0.426454 0.366289" quat="0.63734 0.0780078 0.295358 0.707444" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0413069 0.0171621 0.001" pos="-0.0784752 -0.37553 0.325381" quat="-0.704553 0.294124 -0.461222 0.452073" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.069023 0.0268235 0.001" pos="0.0841184 -0.59651 0.656115" quat="0.115341 -0.189998 -0.407364 0.885806" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0515996 0.0239463 0.001" pos="0.0955984 -0.532284 0.500446" quat="-0.246346 -0.23444 0.169603 0.924979" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0899328 0.0355249 0.001" pos="0.0755734 -0.388476 0.343993" quat="-0.469292 -0.210762 -0.0552866 0.855738" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.11146 -0.315325 0.3" quat="0.948642 0 0 -0.316352" material="board"/>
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
    <body name="avocado" pos="-0.00146045 -0.355325 0.608697" quat="0.987597 -0.154197 -0.029591 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196215 0.0196215 0.0223978" pos="0 0 -0.00523459" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148479 0.0148479 0.0207486" pos="0 0 0.00688384" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0256324 0.000393922 -0.000797061 0.0504925" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000393922 -0.000797061 0.0504925 0.00157569 -0.00318825 0.0753526" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00157569 -0.00318825 0.0753526 0.0035453 -0.00717355 0.100213" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
