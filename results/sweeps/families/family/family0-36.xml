<mujoco model="family0-36">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.026744 -0.321298 0.666006" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.330619 -0.0406821 -0.483456 0.345872" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.30608 -0.0243187 -0.620454 0.345657" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.577474 0.0717898 -0.63648 0.571236" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.341465 0.074136 -0.413631 0.390941" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0463611 0.023 0.001" pos="0.0492066 -0.277964 0.519879" quat="0.705448 0.705448 0.0484039 0.0484039" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0652406 0.0215144 0.001" pos="-0.00684545 -0.445318 0.54537" quat="-0.549493 0.0434328 -0.0597941 0.832223" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.068069 0.0228402 0.001" pos="0.0828173 -0.340199 0.377174" quat="-0.225235 -0.0883683 0.281679 0.928503" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.054749 0.0257372 0.001" pos="0.0922082 -0.519305 0.64599" quat="-0.330609 0.146389 -0.553058 0.750596" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0818634 0.0392096 0.001" pos="-0.0460994 -0.536954 0.654466" quat="0.968315 0.102624 0.227291 -0.0131649" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0647337 0.0271623 0.001" pos="-0.029476 -0.373785 0.537015" quat="-0.641752 0.516293 -0.327691 0.462832" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0737432 0.0325164 0.001" pos="-0.0170175 -0.526682 0.408509" quat="-0.345153 -0.256022 0.369181 0.824031" material="leaf"/>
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
    <body name="avocado" pos="0.0486713 -0.336134 0.549292" quat="0.999825 0.0127908 -0.0136238 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206814 0.0206814 0.0269911" pos="0 0 -0.00727945" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150398 0.0150398 0.0246976" pos="0 0 0.00957297" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0322706 -0.00208274 0.00198049 0.0604641" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00208274 0.00198049 0.0604641 -0.00833097 0.00792196 0.0886575" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00833097 0.00792196 0.0886575 -0.0187447 0.0178244 0.116851" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
