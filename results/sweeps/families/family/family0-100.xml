<mujoco model="family0-100">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0134711 -0.35914 0.605989" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.374961 0.0369075 -0.451266 0.411047" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.569626 0.0695475 -0.534264 0.609342" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.467862 -0.0720898 -0.490717 0.53549" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.415278 0.0468689 -0.412748 0.395344" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.328446 -0.0713646 -0.567241 0.384765" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.369102 0.0502874 -0.408523 0.386976" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0544636 0.023 0.001" pos="0.00179991 -0.333176 0.513657" quat="0.704743 0.704743 -0.0577719 -0.0577719" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0528372 0.0188926 0.001" pos="0.0728112 -0.3645 0.502547" quat="0.169955 0.0748332 -0.0481887 0.981424" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0647953 0.0303209 0.001" pos="0.0896358 -0.42623 0.476542" quat="-0.64225 -0.598747 0.287799 0.382347" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0622712 0.0273113 0.001" pos="0.00301415 -0.682226 0.453657" quat="-0.693423 0.365582 -0.0894311 0.614423" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0527981 0.0169795 0.001" pos="0.101218 -0.684343 0.608649" quat="-0.221651 -0.412262 0.498743 0.729497" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0487251 0.0195122 0.001" pos="0.0971214 -0.597739 0.571713" quat="0.957129 0.269612 -0.054986 0.0905003" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0815824 0.0400892 0.001" pos="0.106381 -0.461654 0.609059" quat="0.780784 -0.514931 -0.171963 0.309276" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0949354 0.0388633 0.001" pos="-0.0762307 -0.331374 0.545951" quat="-0.110393 0.16304 -0.206724 0.958382" material="leaf"/>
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
    <body name="avocado" pos="-0.00813661 -0.38457 0.532443" quat="0.997975 -0.0635603 -0.00230456 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182547 0.0182547 0.0185219" pos="0 0 -0.00722771" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0116743 0.0116743 0.0162447" pos="0 0 0.00950493" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0237496 -0.000554298 0.0017659 0.0412336" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000554298 0.0017659 0.0412336 -0.00221719 0.0070636 0.0587176" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00221719 0.0070636 0.0587176 -0.00498868 0.0158931 0.0762015" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
