<mujoco model="family0-42">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0539324 -0.353517 0.657756" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.371913 0.000304477 -0.437306 0.357818" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.507148 -0.0178535 -0.566932 0.544946" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.600589 0.0657943 -0.575586 0.559587" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.610076 -0.0187597 -0.464197 0.567535" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.303771 0.0354867 -0.420747 0.31001" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0463638 0.023 0.001" pos="0.0424395 -0.310201 0.551367" quat="0.70709 0.70709 0.00488378 0.00488378" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0649268 0.021712 0.001" pos="-0.00154125 -0.563897 0.43345" quat="-0.900989 0.0922849 -0.156687 0.393892" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0665581 0.024848 0.001" pos="0.0269621 -0.425502 0.476591" quat="-0.0972746 -0.0915236 -0.654481 0.744188" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0723135 0.0265519 0.001" pos="0.0930315 -0.624589 0.444189" quat="0.219938 -0.0681203 -0.0563619 0.971499" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0804488 0.0324374 0.001" pos="0.0637226 -0.49051 0.613042" quat="0.421186 -0.310252 -0.133133 0.841796" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0742523 0.026617 0.001" pos="0.0343635 -0.502285 0.347353" quat="0.655475 0.114639 0.266866 0.697132" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0759266 0.0240996 0.001" pos="0.0428007 -0.666209 0.374843" quat="-0.607983 0.410167 -0.233188 0.638547" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0934623 0.0334525 0.001" pos="0.10727 -0.376343 0.34201" quat="0.066678 -0.184709 -0.063129 0.978494" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0591958 0.0241945 0.001" pos="0.0739545 -0.473772 0.326698" quat="0.12928 0.106749 0.665928 0.726933" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.093203 0.0357231 0.001" pos="0.00886606 -0.307473 0.321047" quat="-0.887433 0.0354392 0.213408 0.407018" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0890789 0.04417 0.001" pos="-0.0694519 -0.5534 0.325669" quat="-0.480852 -0.237124 0.271221 0.79937" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0755197 0.0355869 0.001" pos="0.109383 -0.511342 0.33457" quat="-0.55521 0.144871 0.0471386 0.817638" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0899197 0.0331858 0.001" pos="0.0649331 -0.451794 0.363164" quat="-0.403138 -0.331792 0.487817 0.699591" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0508946 0.0241173 0.001" pos="-0.0149582 -0.641451 0.437519" quat="0.201475 0.10544 0.449505 0.863849" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.078712 0.0365153 0.001" pos="0.0885671 -0.430053 0.508903" quat="0.23583 0.417791 0.528847 0.700111" material="leaf"/>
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
    <body name="avocado" pos="0.0383808 -0.367191 0.57993" quat="0.999977 -0.0052744 0.00420212 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180546 0.0180546 0.0251857" pos="0 0 -0.00245625" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0159943 0.0159943 0.0244118" pos="0 0 0.00323014" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0256419 0.00165515 0.00142803 0.0431259" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00165515 0.00142803 0.0431259 0.0066206 0.00571213 0.0606099" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0066206 0.00571213 0.0606099 0.0148964 0.0128523 0.0780938" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
