<mujoco model="family0-28">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.023953 -0.362374 0.673217" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.429971 0.045522 -0.673132 0.44688" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.33879 -0.057485 -0.508856 0.383773" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.415702 -0.0414203 -0.53949 0.418961" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.458118 0.0880827 -0.488806 0.420547" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.339356 -0.0743569 -0.498317 0.389774" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.456746 -0.00627735 -0.412933 0.410574" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0565434 0.023 0.001" pos="0.0371851 -0.307157 0.563023" quat="0.705012 0.705012 0.0543899 0.0543899" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0575811 0.0240965 0.001" pos="-0.0691777 -0.571983 0.515247" quat="-0.734606 0.600605 -0.121039 0.291508" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0905482 0.0450322 0.001" pos="-0.0653768 -0.310595 0.325361" quat="0.755231 0.431596 0.136708 0.473985" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.060267 0.0283877 0.001" pos="0.0640719 -0.388755 0.332801" quat="-0.657993 -0.181323 0.482817 0.548684" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0660292 0.0325121 0.001" pos="0.0404075 -0.48666 0.338822" quat="0.808698 -0.523637 -0.267596 -0.0143091" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0583767 0.0216589 0.001" pos="0.0631113 -0.648104 0.41387" quat="-0.720797 -0.529289 0.102314 0.435702" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0860282 0.0335019 0.001" pos="-0.0149958 -0.671384 0.616134" quat="-0.44618 0.146767 -0.0912498 0.878098" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0821999 0.0314834 0.001" pos="0.0196593 -0.538489 0.472436" quat="0.319607 0.0329786 -0.328368 0.888222" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0922593 0.035062 0.001" pos="-0.0208315 -0.528929 0.382026" quat="0.383804 -0.372481 -0.23527 0.811542" material="leaf"/>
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
    <body name="avocado" pos="0.0343512 -0.363672 0.582314" quat="0.99695 0.0583576 0.0518133 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222753 0.0222753 0.0339477" pos="0 0 -0.00353408" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019578 0.019578 0.0328343" pos="0 0 0.00464756" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0354818 -0.00219175 0.00131153 0.053178" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00219175 0.00131153 0.053178 -0.008767 0.00524613 0.0708742" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.008767 0.00524613 0.0708742 -0.0197257 0.0118038 0.0885703" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
