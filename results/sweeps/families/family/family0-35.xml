<mujoco model="family0-35">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0570324 -0.319086 0.641661" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.597722 0.0812114 -0.436007 0.627626" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.52179 0.0902714 -0.485841 0.482972" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.470228 0.0623776 -0.646064 0.430365" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0527513 0.023 0.001" pos="0.0272194 -0.289409 0.511295" quat="0.707046 0.707046 0.00925155 0.00925155" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0736715 0.0322339 0.001" pos="0.0671833 -0.410079 0.32681" quat="-0.818771 -0.553642 0.141229 -0.0561187" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0880101 0.0368434 0.001" pos="-0.0243816 -0.491256 0.319661" quat="-0.593255 -0.080124 0.488054 0.635163" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0805955 0.0248125 0.001" pos="-0.0449532 -0.664737 0.422147" quat="-0.725765 -0.359482 0.313581 0.495687" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.049422 0.0177041 0.001" pos="-0.0216977 -0.570469 0.342469" quat="0.513868 -0.0655874 -0.0257068 0.854972" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0503638 0.0206472 0.001" pos="0.0985956 -0.333536 0.333211" quat="0.509865 0.385178 0.559655 0.527695" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0972359 0.0329873 0.001" pos="0.101762 -0.665335 0.538282" quat="-0.224647 0.0943897 -0.464489 0.851395" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0701133 0.0250304 0.001" pos="0.0640425 -0.355351 0.610897" quat="0.369376 0.000468804 0.0958238 0.924326" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0748909 0.036234 0.001" pos="0.0456216 -0.498876 0.606334" quat="-0.856463 0.293548 -0.269322 0.328278" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0954348 0.03634 0.001" pos="0.0253358 -0.406385 0.398557" quat="0.421332 -0.0967218 -0.535264 0.725683" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.069432 0.0331111 0.001" pos="0.109222 -0.324439 0.617663" quat="0.229279 -0.0654708 0.529806 0.813911" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0756611 0.0271747 0.001" pos="0.0263178 -0.621695 0.391322" quat="0.658021 -0.530591 -0.236132 0.479294" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0886808 0.0427987 0.001" pos="0.0434599 -0.413672 0.391795" quat="-0.95272 0.100339 0.0563166 0.281221" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0549372 0.0252709 0.001" pos="-0.078693 -0.308353 0.589607" quat="0.829328 -0.474993 -0.293527 0.0209556" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0592368 0.0203837 0.001" pos="-0.0693522 -0.36526 0.324927" quat="0.71695 0.061735 0.148247 0.678376" material="leaf"/>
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
    <body name="avocado" pos="0.0354332 -0.332485 0.533515" quat="0.999963 -0.000796786 0.00860784 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222598 0.0222598 0.0320319" pos="0 0 -0.000924178" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0214581 0.0214581 0.0317407" pos="0 0 0.00121536" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0309561 0.00219267 0.00146962 0.0568117" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00219267 0.00146962 0.0568117 0.00877069 0.00587848 0.0826672" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00877069 0.00587848 0.0826672 0.0197341 0.0132266 0.108523" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
