<mujoco model="family0-1">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0885223 -0.344109 0.641499" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.584779 0.0680273 -0.536004 0.564988" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.556602 0.0862354 -0.600161 0.576663" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.441681 0.0875831 -0.667847 0.486842" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.496599 -0.0748942 -0.464234 0.448678" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.542544 0.0122966 -0.401269 0.501135" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0514545 0.023 0.001" pos="0.0182252 -0.28719 0.49629" quat="0.704037 0.704037 0.0658157 0.0658157" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0932871 0.0322003 0.001" pos="0.0224464 -0.596454 0.387003" quat="0.916772 0.0784685 0.145697 0.363516" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0775904 0.0381602 0.001" pos="-0.0323158 -0.534841 0.594524" quat="0.391389 0.0798703 0.118335 0.909083" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0945975 0.0291941 0.001" pos="0.0796582 -0.641811 0.446344" quat="-0.735799 -0.42233 0.219156 0.48188" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0791569 0.0280825 0.001" pos="-0.0880091 -0.553982 0.328307" quat="-0.397448 0.457897 -0.305628 0.734137" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0657864 0.0261679 0.001" pos="0.0829557 -0.676214 0.437077" quat="-0.944613 0.289091 0.110745 0.108944" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0706424 0.0260571 0.001" pos="-0.0360326 -0.354752 0.617271" quat="-0.885664 0.454865 -0.0889595 -0.027967" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0916421 0.0320224 0.001" pos="0.101683 -0.329714 0.569369" quat="0.842124 0.31931 0.0625812 0.430061" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.073684 0.030628 0.001" pos="-0.0565894 -0.541777 0.627692" quat="0.818881 0.036254 0.00946951 0.572739" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0403845 0.018356 0.001" pos="-0.0722129 -0.307223 0.505702" quat="-0.959609 0.269253 0.0249745 0.0776546" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0746613 0.0313912 0.001" pos="-0.0524985 -0.430989 0.370239" quat="-0.970417 -0.0249576 -0.210768 0.115085" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0437737 0.019487 0.001" pos="0.0588195 -0.629109 0.439704" quat="0.821571 0.498558 0.187218 0.203497" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0442196 0.0209499 0.001" pos="0.0930648 -0.649039 0.326483" quat="-0.358633 0.196322 -0.441885 0.798485" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0676213 0.0271496 0.001" pos="0.0447467 -0.572793 0.555917" quat="-0.753182 -0.214378 -0.087702 0.615685" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0993217 0.0334306 0.001" pos="-0.050553 -0.376745 0.475985" quat="-0.981161 0.0449689 0.145601 0.118747" material="leaf"/>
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
    <body name="avocado" pos="0.0268914 -0.334076 0.520493" quat="0.985764 -0.0155138 0.167415 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211451 0.0211451 0.0277742" pos="0 0 -0.00936616" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142969 0.0142969 0.0248232" pos="0 0 0.0123171" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0351404 0.00203205 -0.00156105 0.0681603" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00203205 -0.00156105 0.0681603 0.00812818 -0.0062442 0.10118" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00812818 -0.0062442 0.10118 0.0182884 -0.0140494 0.1342" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
