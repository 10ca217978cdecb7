<mujoco model="family0-31">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0349816 -0.39465 0.656268" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.330187 0.0588648 -0.546968 0.384688" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.304678 0.055106 -0.556618 0.380707" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.380486 -0.00688813 -0.480404 0.422241" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.520117 0.0696405 -0.398935 0.564054" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.464299 0.0543955 -0.385573 0.414813" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.544536 -0.00213248 -0.474853 0.522626" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0549593 0.023 0.001" pos="0.0489665 -0.328177 0.519122" quat="0.704168 0.704168 -0.0644008 -0.0644008" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0521101 0.0222505 0.001" pos="-0.00234635 -0.595056 0.32224" quat="0.464618 0.309914 0.167667 0.812386" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0618775 0.0255448 0.001" pos="-0.0436389 -0.350974 0.321083" quat="-0.151407 -0.261223 0.264335 0.915951" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.056703 0.0210194 0.001" pos="0.0996311 -0.411349 0.515137" quat="0.981869 0.120937 0.124586 0.0760618" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0730802 0.0296022 0.001" pos="0.0138629 -0.650751 0.424296" quat="0.735441 0.516447 0.0817434 0.43096" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0634927 0.0277096 0.001" pos="0.06803 -0.500949 0.35942" quat="-0.64064 0.248014 -0.499869 0.527447" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0426238 0.0145119 0.001" pos="-0.0229105 -0.306838 0.350461" quat="-0.419874 0.557556 -0.332559 0.634225" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0488883 0.0226597 0.001" pos="-0.0747607 -0.3978 0.456529" quat="0.853482 -0.375316 -0.124684 0.339353" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0804288 0.0263132 0.001" pos="0.08069 -0.522504 0.639463" quat="0.135044 0.112783 -0.514564 0.839206" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0509736 0.0218976 0.001" pos="0.066564 -0.300454 0.396271" quat="0.851014 -0.389555 -0.271571 0.224213" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0817497 0.0344832 0.001" pos="0.024325 -0.688916 0.369521" quat="0.860512 0.245044 0.276957 0.350381" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0433856 0.0171064 0.001" pos="0.109768 -0.594579 0.585499" quat="-0.943481 0.228569 -0.00650476 0.23991" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0887537 0.0404676 0.001" pos="0.0538802 -0.472146 0.481775" quat="0.169134 0.106314 0.114533 0.973125" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0594205 0.0269019 0.001" pos="-0.0224379 -0.627981 0.499208" quat="-0.811572 0.343122 -0.0975864 0.462704" material="leaf"/>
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
    <body name="avocado" pos="0.0435107 -0.383388 0.566939" quat="0.994581 0.004968 -0.103845 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219667 0.0219667 0.0340346" pos="0 0 -0.000886256" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0212507 0.0212507 0.0337553" pos="0 0 0.00116549" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0329208 0.00112432 -0.00115212 0.0517043" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00112432 -0.00115212 0.0517043 0.00449729 -0.00460848 0.0704879" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00449729 -0.00460848 0.0704879 0.0101189 -0.0103691 0.0892714" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
