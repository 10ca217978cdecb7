<mujoco model="family0-73">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.041264 -0.33832 0.685044" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.426417 0.0258793 -0.395732 0.442869" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.517331 0.0223937 -0.577053 0.558143" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.555237 0.0798965 -0.423095 0.571765" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.052571 0.023 0.001" pos="0.0412461 -0.28573 0.523344" quat="0.706587 0.706587 0.0271185 0.0271185" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0556431 0.0252639 0.001" pos="0.0635493 -0.407496 0.639181" quat="-0.837257 0.331253 -0.303759 0.311454" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0932161 0.0374613 0.001" pos="0.0122324 -0.635168 0.626651" quat="0.832621 0.104706 0.237256 0.489375" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0949896 0.0437506 0.001" pos="0.102908 -0.68759 0.519312" quat="0.102746 0.12352 -0.229602 0.959932" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0852196 0.0366461 0.001" pos="0.0466749 -0.593744 0.63009" quat="-0.141446 -0.00778119 0.413151 0.899577" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0544841 0.0254661 0.001" pos="0.0939524 -0.3626 0.616562" quat="-0.83134 -0.528681 -0.0900735 0.145796" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0985966 0.035745 0.001" pos="0.0277883 -0.522522 0.542678" quat="0.211914 -0.129098 0.0337681 0.968135" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0913168 0.0387108 0.001" pos="-0.0131356 -0.648 0.529388" quat="0.535208 -0.549864 -0.20977 0.605969" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.09183 0.0332771 0.001" pos="0.0865934 -0.623763 0.446883" quat="-0.837081 0.234835 -0.190733 0.455816" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0790474 0.0388277 0.001" pos="-0.0420338 -0.366343 0.306401" quat="0.965387 0.0936063 -0.182534 0.161082" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0839972 0.0318201 0.001" pos="-0.0440328 -0.642137 0.475212" quat="0.653691 0.109221 -0.152135 0.733222" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0797862 0.0320861 0.001" pos="0.0240491 -0.583862 0.646975" quat="0.382092 0.339017 0.42991 0.74448" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0805805 0.0250993 0.001" pos="0.106912 -0.396802 0.550099" quat="-0.922313 0.346472 0.102002 0.137447" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0890338 0.0333596 0.001" pos="-0.0320397 -0.474827 0.357996" quat="0.746877 -0.649985 -0.0672955 0.123147" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0848967 0.0287709 0.001" pos="-0.0679429 -0.657615 0.618904" quat="-0.583563 0.200197 0.115574 0.778472" material="leaf"/>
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
    <body name="avocado" pos="0.040241 -0.332022 0.564594" quat="0.998381 0.0554671 0.0125904 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.018591 0.018591 0.0304991" pos="0 0 -0.00172055" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.017316 0.017316 0.029957" pos="0 0 0.00226265" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0302197 -0.000223812 0.000786935 0.0602777" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000223812 0.000786935 0.0602777 -0.000895247 0.00314774 0.0903358" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000895247 0.00314774 0.0903358 -0.0020143 0.00708242 0.120394" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
