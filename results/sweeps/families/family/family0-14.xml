<mujoco model="family0-14">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0258494 -0.367073 0.712068" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.593042 0.023327 -0.64688 0.576739" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.553282 -0.0117386 -0.401537 0.552575" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.615851 0.0380007 -0.596374 0.636986" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0512462 0.023 0.001" pos="0.0168694 -0.32426 0.570719" quat="0.706841 0.706841 -0.0193909 -0.0193909" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0968047 0.0368237 0.001" pos="0.0978949 -0.441134 0.512346" quat="-0.411682 -0.382134 0.314922 0.765059" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0488126 0.0225941 0.001" pos="-0.0243708 -0.508758 0.309885" quat="-0.390081 -0.387322 0.197065 0.811778" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.063809 0.0255239 0.001" pos="-0.00564322 -0.655544 0.451027" quat="0.523134 -0.4781 -0.378744 0.595234" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0566037 0.0265059 0.001" pos="0.0604817 -0.588261 0.545096" quat="0.709103 0.177321 0.399504 0.553287" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.043748 0.0180112 0.001" pos="-0.0443819 -0.630174 0.505544" quat="0.989391 -0.12848 0.0281448 0.0616926" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0402472 0.0179641 0.001" pos="-0.0729119 -0.667172 0.511336" quat="0.37856 0.165004 0.606482 0.679446" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0629202 0.0228093 0.001" pos="-0.0855257 -0.449214 0.306432" quat="0.94927 0.138167 -0.109261 0.260497" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0695247 0.0212816 0.001" pos="-0.0745327 -0.309132 0.339867" quat="0.252964 0.145054 0.488296 0.822518" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0427131 0.0156203 0.001" pos="0.0455091 -0.559089 0.366348" quat="0.950196 0.186134 0.197567 0.15313" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0947605 0.0443642 0.001" pos="-0.0496899 -0.550433 0.302552" quat="0.952335 0.0152603 -0.0916982 0.290545" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0972402 0.0332224 0.001" pos="0.0743784 -0.628503 0.364838" quat="0.151068 -0.208528 -0.218175 0.941326" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0974066 0.0449596 0.001" pos="-0.0239107 -0.456917 0.490487" quat="-0.68027 0.130693 -0.276371 0.666162" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0518008 0.0194678 0.001" pos="0.00150088 -0.582654 0.366882" quat="0.444418 0.263423 0.0269282 0.85579" material="leaf"/>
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
    <body name="avocado" pos="0.0219056 -0.370165 0.593498" quat="0.998107 -0.0391047 0.0474743 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018972 0.018972 0.0270838" pos="0 0 -0.00239679" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0169911 0.0169911 0.0263286" pos="0 0 0.00315195" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0274806 -0.000813587 -0.00068752 0.0577499" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000813587 -0.00068752 0.0577499 -0.00325435 -0.00275008 0.0880193" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00325435 -0.00275008 0.0880193 -0.00732228 -0.00618768 0.118289" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
