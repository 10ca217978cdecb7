<mujoco model="family0-63">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0209971 -0.364053 0.665229" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.515079 -0.0701899 -0.665748 0.486188" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.567893 -0.0190521 -0.515787 0.613092" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.449433 0.0643973 -0.478727 0.454853" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.374128 -0.0233445 -0.574237 0.385976" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.379886 -0.0616594 -0.447381 0.359797" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0495531 0.023 0.001" pos="0.0442655 -0.340526 0.526776" quat="0.706581 0.706581 0.0272574 0.0272574" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0816068 0.0280434 0.001" pos="0.0678795 -0.631069 0.507701" quat="-0.241891 -0.0869741 0.653343 0.712087" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0814409 0.0397727 0.001" pos="-0.0669457 -0.59822 0.650936" quat="-0.233008 0.328936 -0.324398 0.85573" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0437048 0.0182557 0.001" pos="0.00342027 -0.400065 0.416244" quat="-0.49605 -0.470275 0.488579 0.542278" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0812089 0.0310646 0.001" pos="-0.0106279 -0.394142 0.301845" quat="-0.0784092 0.0736235 0.130735 0.985566" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0558002 0.0278441 0.001" pos="-0.0461129 -0.57524 0.620357" quat="-0.957109 0.178191 -0.132196 0.186321" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0536219 0.020957 0.001" pos="0.0691318 -0.664813 0.506736" quat="-0.137751 0.068678 0.419884 0.89443" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0849658 0.0291025 0.001" pos="0.0855348 -0.601805 0.492697" quat="-0.816737 0.504314 -0.226341 0.165464" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0915834 0.0418721 0.001" pos="0.0697527 -0.599065 0.390222" quat="0.940377 -0.181587 0.10359 0.268302" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0998463 0.0334398 0.001" pos="-0.0051378 -0.366364 0.614539" quat="0.879971 -0.457413 -0.0799271 0.10018" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.04424 0.01667 0.001" pos="0.0117634 -0.56831 0.581303" quat="-0.291335 0.131821 -0.10485 0.941676" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0520228 0.0159811 0.001" pos="0.0946837 -0.356877 0.64812" quat="0.0538691 -0.0656516 0.304701 0.948654" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0759734 0.0309963 0.001" pos="-0.0228965 -0.638172 0.568706" quat="-0.0985246 -0.319599 0.581852 0.741348" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0692552 0.0307216 0.001" pos="0.0165797 -0.438886 0.389576" quat="-0.763823 -0.0623378 0.0197729 0.642103" material="leaf"/>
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
    <body name="avocado" pos="0.0491096 -0.388863 0.548739" quat="0.986098 -0.142619 -0.085264 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189536 0.0189536 0.0260979" pos="0 0 -0.00640376" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141577 0.0141577 0.0240803" pos="0 0 0.00842138" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0305017 -0.000834633 -0.00107212 0.0609223" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000834633 -0.00107212 0.0609223 -0.00333853 -0.00428849 0.0913428" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00333853 -0.00428849 0.0913428 -0.0075117 -0.00964909 0.121763" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
