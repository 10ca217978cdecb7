<mujoco model="family0-101">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0142697 -0.374568 0.635657" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.4467 -0.00297176 -0.650997 0.500346" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.594075 -0.0431239 -0.421957 0.594452" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.49111 0.0721231 -0.558475 0.477073" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.057956 0.023 0.001" pos="-0.00611509 -0.335467 0.505046" quat="0.705338 0.705338 0.0499792 0.0499792" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0677567 0.0260559 0.001" pos="0.0801628 -0.444325 0.533437" quat="0.0267564 0.257607 0.184755 0.948045" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0697139 0.021531 0.001" pos="0.0666815 -0.460003 0.433832" quat="-0.822098 -0.49583 0.26227 0.0975757" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0508989 0.0222686 0.001" pos="-0.0112348 -0.582949 0.374528" quat="0.198993 -0.102064 -0.386174 0.894905" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0880761 0.0365473 0.001" pos="0.0165036 -0.396541 0.337157" quat="-0.882931 -0.034595 -0.00431167 0.468206" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0942712 0.0432608 0.001" pos="0.0299637 -0.409056 0.623425" quat="0.915861 0.224273 0.29448 0.155503" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0735344 0.0359369 0.001" pos="-0.0609223 -0.382414 0.625521" quat="0.0225249 -0.210447 0.438591 0.873409" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0517766 0.017427 0.001" pos="0.0666196 -0.54565 0.575879" quat="-0.207685 -0.109673 0.241442 0.941565" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0923603 0.0316423 0.001" pos="0.039837 -0.590598 0.471905" quat="0.390525 0.0353571 -0.361727 0.845809" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0430414 0.0178757 0.001" pos="0.0393264 -0.60461 0.492776" quat="0.282286 0.195321 0.354249 0.869869" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0798239 0.0394336 0.001" pos="-0.0726032 -0.647974 0.571161" quat="-0.207673 -0.305394 0.292325 0.882129" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.045757 0.0185891 0.001" pos="0.0636398 -0.350456 0.606684" quat="-0.142813 0.284783 -0.217047 0.92271" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0568877 0.0263516 0.001" pos="0.0201765 -0.696196 0.567008" quat="0.971322 0.119938 0.121753 0.165302" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0720944 0.0219868 0.001" pos="-0.0068828 -0.357291 0.331949" quat="0.876773 0.160696 0.311158 0.329586" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0971844 0.044919 0.001" pos="0.0671333 -0.501863 0.365701" quat="0.948362 0.197526 0.0371004 0.245392" material="leaf"/>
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
    <body name="avocado" pos="-0.0143817 -0.387219 0.543205" quat="0.996552 0.00458195 0.0828404 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176045 0.0176045 0.0188061" pos="0 0 -0.00596774" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0121584 0.0121584 0.0169259" pos="0 0 0.00784799" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0227739 0.00144479 0.00150189 0.0471139" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00144479 0.00150189 0.0471139 0.00577915 0.00600755 0.0714539" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00577915 0.00600755 0.0714539 0.0130031 0.013517 0.0957939" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
