<mujoco model="family0-80">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0272892 -0.335836 0.675255" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.40916 0.0357194 -0.54873 0.381517" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.478785 -0.0653872 -0.450602 0.453268" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.495413 -0.0158889 -0.504858 0.49128" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0472168 0.023 0.001" pos="0.0258451 -0.314694 0.521654" quat="0.707104 0.707104 -0.0018791 -0.0018791" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0968348 0.0302096 0.001" pos="-0.0872676 -0.510113 0.551121" quat="0.769548 -0.54741 -0.206454 0.255959" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0663104 0.023343 0.001" pos="0.0039155 -0.308411 0.470328" quat="-0.903344 -0.383802 -0.171685 0.0847959" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0806221 0.025285 0.001" pos="0.105653 -0.596478 0.556897" quat="0.811251 -0.41685 0.0732676 0.40341" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0649274 0.0296495 0.001" pos="0.0448694 -0.321409 0.311465" quat="0.350234 -0.130906 -0.373 0.849159" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0520345 0.0220841 0.001" pos="0.0779461 -0.626871 0.472357" quat="-0.837737 0.293214 -0.275074 0.369536" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0468199 0.0188313 0.001" pos="0.0743992 -0.542694 0.64185" quat="-0.763479 -0.567827 0.286769 0.111514" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0934657 0.0291681 0.001" pos="-0.0358284 -0.644631 0.562836" quat="-0.825589 -0.476769 0.286822 0.0939563" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0833437 0.0409287 0.001" pos="0.0264764 -0.533738 0.398413" quat="-0.348161 -0.131808 -0.204864 0.90523" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0476978 0.0157778 0.001" pos="-0.044917 -0.597581 0.602768" quat="0.250689 -0.00860682 -0.281663 0.926146" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.068811 0.0344037 0.001" pos="0.0217717 -0.674598 0.328572" quat="-0.940193 0.250218 -0.143779 0.180984" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0709005 0.0281055 0.001" pos="-0.0777615 -0.635092 0.547625" quat="0.58637 -0.0256568 -0.069502 0.806648" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0714117 0.0324575 0.001" pos="-0.0883114 -0.523212 0.659919" quat="0.645729 -0.190443 -0.306959 0.672712" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0753084 -0.319962 0.3" quat="0.94982 0 0 -0.312798" material="board"/>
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
    <body name="avocado" pos="0.0346916 -0.359962 0.5663" quat="0.993962 -0.0969722 0.0513433 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0203712 0.0203712 0.0223999" pos="0 0 -0.00687032" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142305 0.0142305 0.0202353" pos="0 0 0.00903494" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0272702 -0.00208047 0.000304745 0.0549224" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00208047 0.000304745 0.0549224 -0.00832186 0.00121898 0.0825747" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00832186 0.00121898 0.0825747 -0.0187242 0.00274271 0.110227" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
