<mujoco model="family0-48">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00599447 -0.386569 0.677935" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.509529 0.0702747 -0.51237 0.543851" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.442403 0.0335783 -0.389735 0.497241" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.302598 0.0160578 -0.526637 0.263721" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.563743 -0.00267278 -0.470133 0.547509" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.603316 -0.0196797 -0.478198 0.599859" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.336225 -0.0754567 -0.416024 0.361592" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0559096 0.023 0.001" pos="-0.0243294 -0.339906 0.536238" quat="0.706922 0.706922 -0.0161595 -0.0161595" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0710249 0.0326851 0.001" pos="0.00685286 -0.613628 0.323974" quat="0.826124 0.522699 0.210483 -0.0012482" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.08854 0.0320209 0.001" pos="0.0653141 -0.386663 0.622143" quat="-0.166666 0.292077 -0.224211 0.914682" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0529585 0.0183258 0.001" pos="0.0261451 -0.535505 0.516651" quat="0.933128 -0.154928 -0.132308 0.296248" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0551094 0.0203951 0.001" pos="0.0881384 -0.655211 0.308556" quat="-0.369497 -0.379031 0.432947 0.729633" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0885815 0.0422694 0.001" pos="0.0540276 -0.305999 0.647988" quat="0.45617 0.185133 0.416083 0.764533" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0587882 0.0204629 0.001" pos="0.0041517 -0.541573 0.331459" quat="0.271213 0.222731 0.344258 0.870816" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0501769 0.0161608 0.001" pos="0.00276568 -0.62819 0.346942" quat="-0.897742 -0.0500825 -0.0902221 0.428265" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0479673 0.0175722 0.001" pos="-0.0672411 -0.352061 0.309194" quat="-0.799997 0.211201 -0.248732 0.503519" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.127136 -0.346128 0.3" quat="0.946831 0 0 -0.321731" material="board"/>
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
    <body name="avocado" pos="-0.0171363 -0.386128 0.565783" quat="0.998489 -0.0406066 0.0370296 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212236 0.0212236 0.0214484" pos="0 0 -0.0040388" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0169044 0.0169044 0.0201759" pos="0 0 0.0053113" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0234872 0.000313253 -0.00106308 0.0530789" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000313253 -0.00106308 0.0530789 0.00125301 -0.00425231 0.0826707" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00125301 -0.00425231 0.0826707 0.00281928 -0.00956771 0.112262" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
