<mujoco model="family0-9">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0150763 -0.345499 0.629589" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.375857 0.0182705 -0.416697 0.411337" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.494329 -0.074281 -0.530589 0.487346" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.411173 0.0926898 -0.63096 0.372661" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.397629 0.0356857 -0.599117 0.439385" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.522429 -0.00112507 -0.42959 0.514521" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.499422 0.0172041 -0.658492 0.494561" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0522136 0.023 0.001" pos="-0.00628577 -0.305523 0.490806" quat="0.705804 0.705804 -0.0428992 -0.0428992" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0654538 0.028257 0.001" pos="-0.0360075 -0.68303 0.509369" quat="-0.10529 -0.0186722 -0.222883 0.968963" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.041528 0.0142466 0.001" pos="-0.0818756 -0.306813 0.327071" quat="0.810286 -0.396459 -0.320491 0.289037" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0592624 0.0277689 0.001" pos="-0.02201 -0.694701 0.635365" quat="-0.918841 0.359147 0.0638606 0.150552" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0617918 0.020903 0.001" pos="0.0755143 -0.48217 0.536701" quat="-0.429909 -0.414903 0.195828 0.777615" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0463307 0.0193867 0.001" pos="-0.0885534 -0.45328 0.514061" quat="-0.703203 -0.173585 0.189245 0.662993" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0596525 0.0248596 0.001" pos="0.0517343 -0.617636 0.633582" quat="0.876488 0.28673 -0.155918 0.353898" material="leaf"/>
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
    <body name="avocado" pos="-0.0158069 -0.361196 0.522128" quat="0.992646 -0.110527 -0.0493627 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190376 0.0190376 0.0229244" pos="0 0 -0.00419414" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0152563 0.0152563 0.021603" pos="0 0 0.00551558" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0251186 0.00126993 -0.000917607 0.0526406" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00126993 -0.000917607 0.0526406 0.00507974 -0.00367043 0.0801626" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00507974 -0.00367043 0.0801626 0.0114294 -0.00825846 0.107685" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
