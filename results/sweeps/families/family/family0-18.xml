<mujoco model="family0-18">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00207332 -0.344766 0.617016" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.430547 0.091093 -0.473655 0.459798" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.392698 0.0970392 -0.607242 0.406863" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.447073 0.00462879 -0.571779 0.489744" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.560784 -0.0555975 -0.667758 0.568574" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.619858 0.0400548 -0.497091 0.627961" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0572173 0.023 0.001" pos="-0.0229673 -0.297067 0.489872" quat="0.706842 0.706842 -0.0193499 -0.0193499" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0794787 0.0238496 0.001" pos="8.99967e-05 -0.578922 0.464229" quat="0.892604 -0.43115 -0.0671519 0.113393" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0845454 0.0287464 0.001" pos="-0.0454045 -0.5247 0.499474" quat="-0.902955 -0.0368959 0.204013 0.376418" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0980057 0.0324037 0.001" pos="-0.0638101 -0.526614 0.323596" quat="-0.891397 0.257136 -0.0902748 0.362137" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0471115 0.0148976 0.001" pos="-0.0739684 -0.474033 0.441613" quat="0.025894 -0.201224 -0.318963 0.925797" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0985868 0.0332169 0.001" pos="0.106143 -0.417257 0.560394" quat="-0.879364 -0.30753 -0.109602 0.346601" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0715151 0.027046 0.001" pos="-0.0347589 -0.363665 0.625659" quat="0.263047 0.386488 0.36938 0.803114" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0660718 0.0319994 0.001" pos="0.0845453 -0.429732 0.306716" quat="0.794796 0.533788 0.215224 0.192481" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0652952 0.0219306 0.001" pos="-0.0337455 -0.388122 0.404742" quat="-0.905619 -0.115422 0.270857 0.305236" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0901359 0.040109 0.001" pos="0.087655 -0.552164 0.658862" quat="0.819635 0.496652 -0.0704953 0.276704" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0579409 0.0219706 0.001" pos="-0.0213478 -0.508183 0.327466" quat="0.236086 0.309976 0.471386 0.791185" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0486161 0.020499 0.001" pos="-0.00586149 -0.634687 0.626132" quat="-0.0731747 -0.0148773 -0.508367 0.857897" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0968304 0.0391813 0.001" pos="0.0323349 -0.330132 0.386953" quat="-0.535674 0.303213 -0.376058 0.6926" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.124277 -0.309417 0.3" quat="0.923699 0 0 -0.383118" material="board"/>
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
    <body name="avocado" pos="-0.0142768 -0.349417 0.51452" quat="0.995114 0.00334127 0.0986738 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.020361 0.020361 0.0280033" pos="0 0 -0.00583844" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158498 0.0158498 0.0261638" pos="0 0 0.00767795" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0318417 -0.000906625 0.000593386 0.0555156" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000906625 0.000593386 0.0555156 -0.0036265 0.00237354 0.0791895" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0036265 0.00237354 0.0791895 -0.00815963 0.00534047 0.102863" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
