<mujoco model="family0-78">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.000569795 -0.353347 0.705297" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.563925 -0.0757917 -0.456497 0.601697" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.429833 0.065971 -0.465844 0.403271" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.360336 0.0532784 -0.456735 0.383232" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0575074 0.023 0.001" pos="-0.0199741 -0.310323 0.57319" quat="0.707071 0.707071 -0.00710678 -0.00710678" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0721272 0.0336791 0.001" pos="-0.0102027 -0.50469 0.635479" quat="0.759658 -0.600506 -0.0632273 0.241486" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0674934 0.0228822 0.001" pos="0.0295877 -0.536656 0.410662" quat="-0.890283 -0.271946 0.163409 0.32671" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0922513 0.0445411 0.001" pos="0.0677933 -0.389813 0.499172" quat="0.182657 -0.00706656 -0.511416 0.839666" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0679266 0.0283092 0.001" pos="-0.0471672 -0.647382 0.476677" quat="0.395747 -0.129574 -0.172815 0.892597" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0526581 0.0220218 0.001" pos="-0.0440944 -0.58498 0.305465" quat="-0.291949 -0.469101 0.381636 0.740988" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0902769 0.0323721 0.001" pos="-0.0564114 -0.435518 0.405225" quat="0.930208 -0.272187 -0.081673 0.232287" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0861731 0.0276953 0.001" pos="-0.0185093 -0.626397 0.457279" quat="0.386216 0.255133 0.166601 0.870625" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.125924 -0.31589 0.3" quat="0.974939 0 0 -0.222473" material="board"/>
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
    <geom name="spare_18" type="sphere" size="0.001" pos="68 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0159238 -0.35589 0.602785" quat="0.998362 -0.0570146 0.0047717 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208296 0.0208296 0.0249612" pos="0 0 -0.00644163" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153423 0.0153423 0.0229316" pos="0 0 0.00847118" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0294028 0.00159725 -0.00101695 0.0536941" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00159725 -0.00101695 0.0536941 0.006389 -0.0040678 0.0779853" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.006389 -0.0040678 0.0779853 0.0143753 -0.00915256 0.102277" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
