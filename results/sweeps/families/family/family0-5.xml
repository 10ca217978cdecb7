<mujoco model="family0-5">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0011405 -0.370476 0.629731" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.529315 0.0841789 -0.397292 0.583607" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.339158 -0.0576029 -0.495127 0.324414" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.423249 -0.0487109 -0.451349 0.484333" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.342497 0.0130303 -0.561496 0.395199" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0596737 0.023 0.001" pos="0.00649446 -0.308737 0.49279" quat="0.707015 0.707015 -0.0113651 -0.0113651" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0869249 0.0308013 0.001" pos="0.107534 -0.533825 0.365761" quat="-0.15307 0.153336 -0.411541 0.885264" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0474223 0.0222692 0.001" pos="-0.0831186 -0.305187 0.59426" quat="0.663311 0.187881 0.365601 0.625344" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0848552 0.0334299 0.001" pos="0.0614724 -0.361617 0.349195" quat="0.399466 0.342392 0.366959 0.767161" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0951514 0.0340612 0.001" pos="-0.0255078 -0.638075 0.657006" quat="-0.600675 -0.565449 0.174141 0.53771" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0757333 0.0281085 0.001" pos="0.0649304 -0.621255 0.406447" quat="-0.596527 0.318034 -0.284991 0.679551" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0496725 0.0184153 0.001" pos="0.0320219 -0.694376 0.340229" quat="0.905756 -0.364466 -0.211007 -0.047392" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0611092 0.023602 0.001" pos="-0.0358723 -0.549743 0.638666" quat="0.601397 0.0705435 -0.294423 0.739365" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0623345 0.0213357 0.001" pos="-0.0732925 -0.436807 0.557978" quat="0.226811 0.168638 0.655166 0.700625" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0812749 0.03672 0.001" pos="0.0816871 -0.451636 0.36981" quat="0.934146 -0.262851 -0.00357277 0.241385" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0681796 0.033983 0.001" pos="0.0240863 -0.438779 0.3653" quat="0.96527 -0.248275 0.0501806 0.0639879" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0551382 0.025624 0.001" pos="0.0866156 -0.469784 0.452862" quat="-0.436092 0.118629 -0.522157 0.723258" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0892185 0.0427421 0.001" pos="-0.0649137 -0.336371 0.445221" quat="0.584231 -0.474137 -0.137208 0.644238" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.051476 0.0233357 0.001" pos="0.0645957 -0.693835 0.503088" quat="0.0691122 0.00358069 -0.305733 0.949599" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0944499 0.0425525 0.001" pos="0.0013157 -0.681715 0.591427" quat="0.125829 0.116628 -0.669118 0.723081" material="leaf"/>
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
    <body name="avocado" pos="0.00187828 -0.360059 0.528883" quat="0.9952 0.0561915 -0.0801175 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221476 0.0221476 0.0219031" pos="0 0 -0.00732697" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150179 0.0150179 0.0195946" pos="0 0 0.00963546" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0272301 0.00146618 0.000106207 0.0516745" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00146618 0.000106207 0.0516745 0.00586473 0.000424828 0.0761189" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00586473 0.000424828 0.0761189 0.0131957 0.000955863 0.100563" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
