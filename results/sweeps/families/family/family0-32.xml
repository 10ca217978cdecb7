<mujoco model="family0-32">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0379547 -0.382279 0.653401" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.338539 0.0122875 -0.423507 0.299572" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.590406 -0.0550827 -0.543778 0.615468" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.613429 0.0424004 -0.501551 0.646601" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.416156 0.0944356 -0.396319 0.402516" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0579095 0.023 0.001" pos="0.0392112 -0.323132 0.481963" quat="0.706816 0.706816 -0.0202863 -0.0202863" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0925115 0.0318602 0.001" pos="0.0893221 -0.499342 0.321741" quat="-0.587537 0.276781 -0.601421 0.46528" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0973484 0.0301861 0.001" pos="-0.0216262 -0.481582 0.595313" quat="0.822515 0.0444973 -0.0321644 0.566087" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0609266 0.0277576 0.001" pos="0.000532635 -0.612363 0.310779" quat="0.871643 -0.399011 -0.235353 0.16012" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0591247 0.0295346 0.001" pos="0.0908437 -0.650713 0.415797" quat="0.438756 0.00863993 -0.258297 0.86064" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0535303 0.0178462 0.001" pos="0.00180992 -0.443413 0.483926" quat="-0.980018 0.078542 0.0375453 0.178844" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0532798 0.0235564 0.001" pos="-0.00447134 -0.335896 0.384752" quat="0.414661 -0.143647 -0.372939 0.81752" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0606527 0.0221384 0.001" pos="-0.0815636 -0.691647 0.325599" quat="-0.807834 -0.355981 0.347172 0.316471" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0621632 0.0197047 0.001" pos="0.00660524 -0.476429 0.457106" quat="-0.810856 -0.0318964 0.0721595 0.579904" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0805607 0.0313608 0.001" pos="0.0157745 -0.635493 0.59836" quat="0.46736 0.0599491 0.534239 0.701833" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0464796 0.0181048 0.001" pos="-0.0197179 -0.537554 0.629525" quat="-0.455922 -0.0516017 -0.291634 0.839298" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0651377 -0.324157 0.3" quat="0.977901 0 0 -0.20907" material="board"/>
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
    <body name="avocado" pos="0.0448623 -0.364157 0.53795" quat="0.99493 0.0649696 -0.0767656 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214633 0.0214633 0.0316457" pos="0 0 -0.00646437" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167877 0.0167877 0.029609" pos="0 0 0.00850109" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0361101 0.00122111 -0.000330502 0.0629112" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00122111 -0.000330502 0.0629112 0.00488445 -0.00132201 0.0897123" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00488445 -0.00132201 0.0897123 0.01099 -0.00297452 0.116513" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
