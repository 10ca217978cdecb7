<mujoco model="family0-23">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0111849 -0.336727 0.644833" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.348719 0.0986591 -0.562967 0.363695" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.579529 0.0475161 -0.540398 0.641712" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.379495 -0.0472954 -0.484423 0.379165" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.471151 0.0552263 -0.538376 0.543322" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0467706 0.023 0.001" pos="0.00806531 -0.312404 0.509947" quat="0.70707 0.70707 0.00724608 0.00724608" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0847296 0.0400187 0.001" pos="0.0667898 -0.53408 0.474673" quat="0.217005 0.287437 0.371407 0.855772" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0902226 0.0346122 0.001" pos="-0.0662754 -0.432465 0.596559" quat="0.71563 0.299311 0.422107 0.469161" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0922073 0.0341677 0.001" pos="-0.0465429 -0.532122 0.59043" quat="-0.745906 -0.172043 -0.142456 0.62748" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0612697 0.0301617 0.001" pos="-0.0623184 -0.315017 0.551413" quat="0.909413 -0.276764 -0.0644813 0.303665" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0533701 0.0234345 0.001" pos="0.108486 -0.664614 0.489935" quat="0.0302621 0.194583 0.296926 0.934375" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.063179 0.0194268 0.001" pos="0.0622569 -0.574114 0.356274" quat="0.666518 -0.275864 -0.336165 0.605513" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0513488 0.024885 0.001" pos="-0.0822675 -0.47465 0.580983" quat="0.464828 0.107583 0.167042 0.86282" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0700169 0.0315053 0.001" pos="0.0196825 -0.466974 0.337245" quat="0.755409 -0.464732 -0.408192 0.216244" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0909723 0.0422275 0.001" pos="0.0659984 -0.545218 0.405712" quat="-0.275175 -0.189439 0.378841 0.863059" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0495412 0.0188578 0.001" pos="-0.0598628 -0.54001 0.451658" quat="0.2618 -0.340326 -0.391341 0.813936" material="leaf"/>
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
    <body name="avocado" pos="0.00128512 -0.368183 0.559373" quat="0.997144 -0.0699103 0.0285744 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210238 0.0210238 0.0258332" pos="0 0 -0.00493759" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166913 0.0166913 0.0242776" pos="0 0 0.00649327" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0287708 0.000543108 0.00213264 0.048992" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000543108 0.00213264 0.048992 0.00217243 0.00853054 0.0692132" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00217243 0.00853054 0.0692132 0.00488798 0.0191937 0.0894343" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
