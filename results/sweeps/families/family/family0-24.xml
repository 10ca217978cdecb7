<mujoco model="family0-24">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0428924 -0.374306 0.732218" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.366449 -0.0259048 -0.630672 0.419795" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.355548 0.00293434 -0.641197 0.40643" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.514807 -0.0711796 -0.626105 0.546023" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0582642 0.023 0.001" pos="-0.0284572 -0.329974 0.567106" quat="0.707094 0.707094 -0.00430304 -0.00430304" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0525746 0.0234708 0.001" pos="-0.0453508 -0.486431 0.514625" quat="-0.126384 0.0867043 -0.05915 0.986413" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0518414 0.018138 0.001" pos="-0.00226255 -0.615946 0.620984" quat="0.38631 0.243895 -0.0283684 0.889087" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0412569 0.0184194 0.001" pos="-0.0607667 -0.364187 0.404523" quat="-0.733592 0.640353 0.0744397 0.215056" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0512375 0.0234057 0.001" pos="0.00237827 -0.623649 0.40919" quat="0.612569 0.201003 -0.118865 0.755135" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0728486 0.0234448 0.001" pos="0.0824555 -0.649066 0.478402" quat="-0.653409 -0.136466 0.118342 0.735139" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.057569 0.0224204 0.001" pos="0.0826739 -0.416626 0.577608" quat="-0.969209 0.0286459 -0.0641111 0.236015" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.134499 -0.342567 0.3" quat="0.964783 0 0 -0.263046" material="board"/>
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
    <geom name="spare_19" type="sphere" size="0.001" pos="69 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0244995 -0.382567 0.605678" quat="0.999839 0.0113181 -0.0139181 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222516 0.0222516 0.0271913" pos="0 0 -0.00398868" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018596 0.018596 0.0259346" pos="0 0 0.00524539" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.02918 -0.00165184 0.00123652 0.0617143" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00165184 0.00123652 0.0617143 -0.00660737 0.00494608 0.0942486" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00660737 0.00494608 0.0942486 -0.0148666 0.0111287 0.126783" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
