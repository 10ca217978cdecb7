<mujoco model="family0-12">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0133705 -0.340473 0.683644" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.429983 -0.0631563 -0.622322 0.507811" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.607745 -0.0794643 -0.656661 0.646001" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.369765 0.0394575 -0.617053 0.371355" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.404284 -0.0356329 -0.447466 0.393779" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.59269 -0.0460303 -0.411519 0.562643" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.394702 0.0970665 -0.665805 0.453681" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0467839 0.023 0.001" pos="0.000716275 -0.27687 0.523489" quat="0.706892 0.706892 -0.0174067 -0.0174067" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0549248 0.0264498 0.001" pos="0.011636 -0.439107 0.421046" quat="0.84265 -0.482272 -0.218372 -0.0983281" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0707811 0.0215394 0.001" pos="-0.043794 -0.407348 0.571102" quat="0.681674 0.342301 0.446186 0.468047" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0594392 0.0211473 0.001" pos="0.030972 -0.519727 0.45916" quat="0.0275823 -0.0594696 -0.34625 0.935849" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.060158 0.0281577 0.001" pos="-0.0752548 -0.310692 0.506183" quat="0.115623 0.126996 -0.48071 0.859896" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0858772 0.0313974 0.001" pos="-0.0608805 -0.605895 0.609682" quat="-0.942705 0.197441 0.138771 0.230361" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0719396 0.0283065 0.001" pos="-0.0504519 -0.460548 0.62085" quat="-0.679501 -0.154354 0.126569 0.705998" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0907133 0.0420313 0.001" pos="-0.0885946 -0.394876 0.645971" quat="0.0842001 0.115651 -0.0258223 0.989378" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0901978 0.0355409 0.001" pos="-0.0672915 -0.686586 0.425351" quat="0.916845 -0.0407198 0.230899 0.323146" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0666156 0.0218685 0.001" pos="-0.0403182 -0.444513 0.406462" quat="0.289597 0.046097 0.0336872 0.955444" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0646146 0.0225483 0.001" pos="-0.0602337 -0.655899 0.362411" quat="0.654906 -0.370707 -0.395319 0.526686" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0533664 0.0257065 0.001" pos="-0.047398 -0.33422 0.342371" quat="-0.577962 -0.512641 0.395708 0.496563" material="leaf"/>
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
    <body name="avocado" pos="0.00033436 -0.336034 0.573634" quat="0.992817 0.105644 -0.0561514 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195238 0.0195238 0.0271118" pos="0 0 -0.00711731" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0143102 0.0143102 0.0248694" pos="0 0 0.00935975" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0322291 -0.000144451 0.00209996 0.0579263" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000144451 0.00209996 0.0579263 -0.000577804 0.00839985 0.0836234" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000577804 0.00839985 0.0836234 -0.00130006 0.0188997 0.109321" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
