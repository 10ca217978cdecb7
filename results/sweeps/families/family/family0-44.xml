<mujoco model="family0-44">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.000754908 -0.345786 0.66124" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.554073 -0.0521763 -0.58124 0.600083" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.492918 -0.0759058 -0.389323 0.572907" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.339502 0.00283748 -0.639088 0.343315" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.530677 -0.0501704 -0.402541 0.497565" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.54259 0.072171 -0.528701 0.599761" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.053737 0.023 0.001" pos="-0.0209612 -0.301541 0.510671" quat="0.706166 0.706166 -0.0364722 -0.0364722" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0653115 0.0300535 0.001" pos="-0.0507289 -0.314428 0.324993" quat="-0.726001 -0.471329 0.298427 0.402134" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0722617 0.0258545 0.001" pos="0.0154486 -0.580489 0.628851" quat="-0.35287 -0.123525 -0.221101 0.900744" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0591491 0.0180543 0.001" pos="-0.0555461 -0.495752 0.43306" quat="0.79294 -0.061725 0.0957386 0.598556" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0611371 0.0223971 0.001" pos="0.0556858 -0.322328 0.486882" quat="0.99619 -0.0203893 -0.084142 0.0105265" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0477314 0.0191837 0.001" pos="-0.0794073 -0.482542 0.656558" quat="-0.399701 0.149766 -0.644767 0.634102" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0608084 0.0216785 0.001" pos="-0.0438306 -0.568609 0.331737" quat="0.978393 -0.0704717 0.183332 0.064575" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0895201 0.0408715 0.001" pos="0.0878336 -0.577159 0.639875" quat="-0.408941 0.563791 -0.380652 0.608285" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0868349 0.0338744 0.001" pos="-0.0129781 -0.358852 0.654958" quat="0.511604 -0.561981 -0.340438 0.553662" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0944322 0.0470915 0.001" pos="0.0113045 -0.648249 0.574442" quat="-0.34116 -0.319062 0.271771 0.841398" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0831491 0.0376181 0.001" pos="0.0727936 -0.585494 0.418596" quat="0.816938 0.129599 0.308779 0.469545" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0565532 0.0251479 0.001" pos="-0.0310033 -0.376033 0.315475" quat="0.967833 -0.127578 0.150409 0.156206" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.042445 0.0144909 0.001" pos="-0.0577824 -0.510006 0.497293" quat="0.20212 -0.343927 -0.473786 0.785105" material="leaf"/>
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
    <body name="avocado" pos="-0.0176256 -0.355546 0.531619" quat="0.999995 0.000442641 0.0030535 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213835 0.0213835 0.0288863" pos="0 0 -0.00564562" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0168938 0.0168938 0.0271076" pos="0 0 0.00742438" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0325319 0.00178653 0.0010972 0.0649258" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00178653 0.0010972 0.0649258 0.00714614 0.00438878 0.0973196" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00714614 0.00438878 0.0973196 0.0160788 0.00987476 0.129713" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
