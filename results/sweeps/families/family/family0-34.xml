<mujoco model="family0-34">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0435569 -0.328591 0.640187" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.342143 0.0779576 -0.540249 0.389832" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.527497 -0.0455356 -0.505739 0.494922" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.380887 0.0514965 -0.587217 0.425037" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0565351 0.023 0.001" pos="0.0515213 -0.280237 0.488921" quat="0.705166 0.705166 0.0523486 0.0523486" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0414768 0.0161379 0.001" pos="0.0210491 -0.596891 0.46759" quat="0.123379 -0.344786 -0.47174 0.802099" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0586383 0.017706 0.001" pos="0.0383788 -0.678048 0.440635" quat="0.886463 0.369995 -0.0687601 0.269369" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0837542 0.0271758 0.001" pos="-0.0365493 -0.413595 0.350282" quat="-0.364647 0.015454 0.625384 0.689702" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0430861 0.0189958 0.001" pos="-0.0738085 -0.462384 0.471395" quat="0.0174768 0.0632416 -0.517333 0.853265" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0613591 0.0304827 0.001" pos="-0.0513822 -0.414707 0.633525" quat="0.751821 0.163411 0.323812 0.550643" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0740817 0.0341133 0.001" pos="-0.0385217 -0.318278 0.316981" quat="-0.548984 0.416755 -0.136104 0.711624" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0844057 0.0370613 0.001" pos="0.0332286 -0.647928 0.352387" quat="-0.61178 0.445663 -0.163155 0.632843" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0693578 0.0252441 0.001" pos="0.0530311 -0.375438 0.38749" quat="0.850899 0.396772 -0.0481982 0.340911" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0652936 -0.293876 0.3" quat="0.949273 0 0 -0.314454" material="board"/>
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
    <body name="avocado" pos="0.0447064 -0.333876 0.535123" quat="0.993921 -0.106774 -0.026821 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178999 0.0178999 0.0278593" pos="0 0 -0.00339289" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154042 0.0154042 0.0267904" pos="0 0 0.00446189" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0292522 0.000498226 -0.00190467 0.0540681" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000498226 -0.00190467 0.0540681 0.0019929 -0.00761867 0.078884" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0019929 -0.00761867 0.078884 0.00448403 -0.017142 0.1037" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
