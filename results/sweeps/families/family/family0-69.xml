<mujoco model="family0-69">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.022848 -0.361285 0.626369" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.476462 -0.0439878 -0.652644 0.523026" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.578071 0.0604439 -0.545657 0.650533" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.394909 -0.0575348 -0.506294 0.445924" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.368946 0.0312105 -0.554761 0.334013" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.402893 0.0729865 -0.628354 0.445695" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.370156 0.0317073 -0.489936 0.349182" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0584651 0.023 0.001" pos="0.0420918 -0.297112 0.488081" quat="0.706896 0.706896 -0.0172628 -0.0172628" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0970916 0.0421863 0.001" pos="0.073376 -0.638848 0.316323" quat="-0.654326 -0.0717342 0.00865275 0.752753" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0644029 0.0316094 0.001" pos="-0.0444939 -0.332855 0.616466" quat="-0.78317 -0.436069 -0.0460897 0.440868" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0776251 0.0237678 0.001" pos="-0.00713396 -0.45936 0.589446" quat="0.133498 -0.171979 0.47388 0.853252" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.080024 0.036766 0.001" pos="-0.0467993 -0.454681 0.643846" quat="-0.925911 -0.239908 0.233296 0.175231" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0912795 0.0445882 0.001" pos="-0.0488939 -0.31909 0.389561" quat="-0.0149956 0.102954 -0.124526 0.986747" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0455125 0.0207258 0.001" pos="-0.0796171 -0.313556 0.412135" quat="-0.891298 -0.172527 -0.0256901 0.418524" material="leaf"/>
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
    <body name="avocado" pos="0.0357398 -0.35403 0.540246" quat="0.988606 0.091128 -0.119806 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194479 0.0194479 0.0257571" pos="0 0 -0.000352928" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0191103 0.0191103 0.0256459" pos="0 0 0.000464125" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.02411 0.000893055 0.00096273 0.0449337" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000893055 0.00096273 0.0449337 0.00357222 0.00385092 0.0657574" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00357222 0.00385092 0.0657574 0.0080375 0.00866457 0.0865811" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
