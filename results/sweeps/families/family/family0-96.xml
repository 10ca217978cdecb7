<mujoco model="family0-96">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0127107 -0.366662 0.620293" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.470605 0.0994813 -0.520727 0.456906" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.510706 -0.0239362 -0.669793 0.471487" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.615102 0.0885226 -0.663687 0.652836" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.376353 -0.032676 -0.400771 0.349278" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.550491 -0.0332107 -0.604715 0.539568" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0473364 0.023 0.001" pos="0.0148199 -0.319848 0.473091" quat="0.706949 0.706949 0.0149505 0.0149505" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0892398 0.0272144 0.001" pos="0.00794496 -0.358183 0.657529" quat="-0.910278 -0.148552 0.103548 0.372295" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0721739 0.033583 0.001" pos="0.0789368 -0.618401 0.510189" quat="0.336434 0.00440969 -0.488498 0.805085" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0906675 0.0415449 0.001" pos="0.0549133 -0.682849 0.360951" quat="0.385724 0.213138 0.0839467 0.893724" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.052709 0.0224007 0.001" pos="0.00192271 -0.452636 0.363841" quat="-0.25969 0.267747 -0.111198 0.921145" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0607141 0.0185128 0.001" pos="-0.084588 -0.614868 0.383656" quat="0.570028 -0.156949 -0.470269 0.655196" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0908357 0.0407267 0.001" pos="0.0779201 -0.324576 0.387318" quat="-0.239333 0.194687 -0.103115 0.945613" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0405439 0.019712 0.001" pos="0.0881663 -0.60194 0.357723" quat="-0.55868 -0.200583 0.416683 0.68849" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0769316 0.0376957 0.001" pos="-0.0316102 -0.381516 0.595437" quat="-0.443964 0.0962236 0.242434 0.857242" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.06829 0.0225654 0.001" pos="0.100678 -0.443882 0.654443" quat="-0.832528 0.2348 0.00268993 0.501755" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0586428 0.0181507 0.001" pos="0.0231626 -0.452287 0.511101" quat="-0.942533 -0.0276468 -0.0535531 0.328632" material="leaf"/>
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
    <body name="avocado" pos="0.00639331 -0.372105 0.514755" quat="0.998745 -0.0235617 0.0441915 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220136 0.0220136 0.0324165" pos="0 0 -0.00518593" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0181146 0.0181146 0.0307826" pos="0 0 0.00681986" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0356025 -0.000337191 5.07126e-05 0.0590093" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000337191 5.07126e-05 0.0590093 -0.00134876 0.00020285 0.0824162" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00134876 0.00020285 0.0824162 -0.00303472 0.000456413 0.105823" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
