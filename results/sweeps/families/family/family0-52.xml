<mujoco model="family0-52">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0240469 -0.345159 0.727047" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.357219 -0.0378117 -0.65877 0.386989" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.525334 0.040651 -0.593934 0.55866" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.586403 -0.0351356 -0.614523 0.642735" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.405801 0.0832309 -0.44382 0.370985" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.313055 0.0629841 -0.545077 0.273223" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0528545 0.023 0.001" pos="-0.0229601 -0.291834 0.582345" quat="0.707105 0.707105 0.00166457 0.00166457" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0920549 0.0445376 0.001" pos="0.0771999 -0.436317 0.523584" quat="-0.398777 0.195678 0.0584303 0.894021" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0976324 0.0320335 0.001" pos="-0.0699853 -0.693245 0.313312" quat="0.95471 -0.0982549 -0.25077 0.126447" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0696878 0.0260508 0.001" pos="0.101161 -0.449242 0.408035" quat="-0.980403 -0.0843915 -0.0416996 0.173056" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0558952 0.0210941 0.001" pos="-0.0791957 -0.696401 0.471789" quat="0.377353 -0.101854 -0.487706 0.780624" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0484643 0.0188131 0.001" pos="0.102093 -0.670901 0.383542" quat="0.916302 -0.202897 0.125051 0.321848" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0581602 0.0280264 0.001" pos="-0.0890508 -0.339858 0.344394" quat="0.298238 0.111369 0.39069 0.86372" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0497339 0.0235324 0.001" pos="0.013518 -0.598491 0.568813" quat="0.382233 0.117782 0.328109 0.855786" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0599394 0.0224809 0.001" pos="-0.0475019 -0.388093 0.364641" quat="0.812393 -0.554216 -0.0339578 0.17807" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0700094 0.0324397 0.001" pos="-0.0889155 -0.509326 0.622459" quat="0.2628 -0.1509 -0.532177 0.79054" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0829123 0.0367027 0.001" pos="0.0293806 -0.680858 0.578571" quat="0.952811 -0.299757 0.0425668 0.0220435" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.078918 0.0267249 0.001" pos="0.0772676 -0.403243 0.389466" quat="0.427997 -0.525275 -0.385283 0.626467" material="leaf"/>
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
    <body name="avocado" pos="-0.0133621 -0.346096 0.600975" quat="0.998052 -0.0623826 -0.00111073 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218659 0.0218659 0.0270652" pos="0 0 -0.000227508" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0216318 0.0216318 0.0269935" pos="0 0 0.000299189" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0252927 -0.00115613 -0.0016412 0.0586052" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00115613 -0.0016412 0.0586052 -0.00462451 -0.0065648 0.0919177" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00462451 -0.0065648 0.0919177 -0.0104051 -0.0147708 0.12523" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
