<mujoco model="family0-56">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0199772 -0.415666 0.64937" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.400672 0.000792634 -0.50822 0.357671" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.378758 0.0884953 -0.640408 0.406974" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.432644 -0.0311461 -0.566709 0.49933" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.52404 0.0680225 -0.559633 0.484171" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.402448 0.0565059 -0.518407 0.453901" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0561438 0.023 0.001" pos="0.0385084 -0.343139 0.50475" quat="0.706892 0.706892 0.0174377 0.0174377" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0656201 0.021333 0.001" pos="-0.0785541 -0.324095 0.630534" quat="0.375008 -0.198779 -0.323308 0.84577" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0481719 0.0162824 0.001" pos="0.0200631 -0.57515 0.566909" quat="-0.0659018 -0.064881 0.373325 0.923079" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0421541 0.0201924 0.001" pos="0.087312 -0.518505 0.317764" quat="0.100723 -0.19467 -0.279338 0.934842" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0849527 0.0419827 0.001" pos="-0.0405658 -0.486165 0.385636" quat="-0.664302 -0.0645541 0.342038 0.661473" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0960157 0.0466058 0.001" pos="-0.0656368 -0.301112 0.601008" quat="0.468292 0.318879 0.302877 0.766345" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0544535 0.0166003 0.001" pos="0.0550364 -0.303667 0.347534" quat="0.536642 -0.0749952 -0.221098 0.810868" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0826122 0.0287606 0.001" pos="0.0425789 -0.53249 0.340924" quat="0.558398 0.163145 0.242439 0.776401" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0947982 0.0447089 0.001" pos="0.0624154 -0.518333 0.376051" quat="0.415416 0.0667084 0.508297 0.751408" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0500091 0.0247095 0.001" pos="0.0806285 -0.670967 0.598619" quat="0.545157 -0.157619 -0.60141 0.562375" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0981696 0.0377322 0.001" pos="-0.0127384 -0.543279 0.536631" quat="-0.0287963 0.116248 0.369787 0.921365" material="leaf"/>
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
    <body name="avocado" pos="0.0331172 -0.387226 0.553338" quat="0.99802 0.0590066 0.0217655 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204851 0.0204851 0.032558" pos="0 0 -0.001197" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195522 0.0195522 0.0321809" pos="0 0 0.00157414" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0317551 -0.0019303 -0.00188503 0.0538537" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0019303 -0.00188503 0.0538537 -0.0077212 -0.00754011 0.0759523" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0077212 -0.00754011 0.0759523 -0.0173727 -0.0169653 0.0980509" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
