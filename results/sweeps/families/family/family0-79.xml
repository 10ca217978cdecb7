<mujoco model="family0-79">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.00043994 -0.390009 0.629557" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.483931 0.000941385 -0.51048 0.503699" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.518471 0.0343825 -0.607321 0.472661" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.396511 0.0007402 -0.405778 0.393416" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0592126 0.023 0.001" pos="0.0426971 -0.341346 0.486968" quat="0.706503 0.706503 -0.0292211 -0.0292211" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0567569 0.0194478 0.001" pos="-0.0082865 -0.689822 0.302962" quat="-0.592498 -0.156679 0.339347 0.713612" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0490679 0.0217501 0.001" pos="0.0154356 -0.403082 0.651453" quat="0.296494 -0.0473019 0.422387 0.855244" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0884454 0.0430088 0.001" pos="0.10336 -0.624303 0.624858" quat="-0.128202 0.0389699 0.516653 0.845645" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0734246 0.0341335 0.001" pos="0.0371835 -0.461749 0.348362" quat="0.908109 0.274569 0.293134 0.118417" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0723186 0.0297673 0.001" pos="-0.0335031 -0.315896 0.468279" quat="-0.478129 -0.0681793 0.0994931 0.869968" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0884213 0.0268128 0.001" pos="0.0275287 -0.480749 0.397918" quat="-0.428478 -0.386246 0.277601 0.768218" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0856365 0.027495 0.001" pos="0.0909224 -0.561571 0.535987" quat="-0.649986 0.132282 -0.207774 0.718923" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0482922 0.0208877 0.001" pos="0.0529489 -0.630319 0.35784" quat="0.219452 0.0987903 -0.596843 0.765415" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0598712 0.0200257 0.001" pos="-0.00155425 -0.647057 0.597476" quat="-0.0825005 -0.332765 0.481581 0.806561" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0517444 0.0254556 0.001" pos="0.0633348 -0.491044 0.434153" quat="-0.0906937 0.363575 -0.552167 0.744782" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0535225 0.020981 0.001" pos="0.00389492 -0.641607 0.462335" quat="-0.946866 0.250639 -0.138037 0.146871" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0733135 0.0274653 0.001" pos="-0.0264534 -0.512048 0.580808" quat="0.270855 -0.279489 -0.0787688 0.917779" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0576681 0.0270406 0.001" pos="0.0552553 -0.48516 0.473003" quat="-0.95409 -0.284047 0.0367126 0.0876447" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0835421 0.029997 0.001" pos="0.0929073 -0.691942 0.343199" quat="0.453015 0.320028 0.358319 0.750977" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0758529 -0.344139 0.3" quat="0.964382 0 0 -0.264514" material="board"/>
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
    <body name="avocado" pos="0.0341471 -0.384139 0.537649" quat="0.995535 -0.0414644 -0.0847948 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195326 0.0195326 0.027771" pos="0 0 -0.00520758" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0155715 0.0155715 0.0261302" pos="0 0 0.00684833" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0309786 -0.00206822 -0.00152013 0.0525273" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00206822 -0.00152013 0.0525273 -0.00827286 -0.00608053 0.0740761" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00827286 -0.00608053 0.0740761 -0.0186139 -0.0136812 0.0956248" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
