<mujoco model="family0-43">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.0463596 -0.348001 0.649872" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.39804 0.0440042 -0.40789 0.402178" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.571288 0.0455882 -0.648705 0.574848" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.556522 0.0915161 -0.607627 0.541347" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.300505 0.0446837 -0.508378 0.345981" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.308721 0.0395927 -0.470033 0.378197" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.313322 0.0320581 -0.395558 0.344164" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0581193 0.023 0.001" pos="0.0319808 -0.285664 0.511723" quat="0.707103 0.707103 0.00227969 0.00227969" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0943837 0.0360392 0.001" pos="0.00196469 -0.658143 0.573593" quat="0.49849 -0.209328 0.0139624 0.841127" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0402019 0.0160818 0.001" pos="0.105249 -0.461451 0.459631" quat="0.542113 -0.248741 -0.10698 0.795485" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0901921 0.0369996 0.001" pos="0.0685681 -0.461319 0.413097" quat="-0.395025 -0.264708 0.389342 0.788859" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0802875 0.0387686 0.001" pos="0.0132 -0.53763 0.421877" quat="-0.974155 -0.164346 -0.0812825 0.131931" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0766398 0.0358499 0.001" pos="-0.0474756 -0.344394 0.637366" quat="0.882162 0.391127 0.0138795 0.261948" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0792047 0.0246738 0.001" pos="-0.0589276 -0.365792 0.383716" quat="0.548996 0.282357 0.353828 0.702626" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0468494 0.0155226 0.001" pos="-0.0860201 -0.642875 0.580349" quat="-0.758753 -0.161954 -0.0490144 0.629017" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0584419 0.0224889 0.001" pos="-0.0232953 -0.667846 0.61493" quat="-0.580865 0.480717 -0.233034 0.614168" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.078906 0.0327547 0.001" pos="-0.0491734 -0.347607 0.49431" quat="0.858967 -0.171069 0.135146 0.463299" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0984101 0.0342711 0.001" pos="-0.0363183 -0.337652 0.59928" quat="0.373391 0.0204144 -0.245053 0.894489" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0822777 0.0279128 0.001" pos="-0.0376098 -0.672414 0.546845" quat="0.247535 0.0297393 0.211318 0.945085" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0840525 0.0338124 0.001" pos="0.0866147 -0.348045 0.340506" quat="-0.652546 0.106235 -0.398899 0.635435" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.076763 0.0298597 0.001" pos="-0.0261121 -0.582521 0.538813" quat="0.773351 -0.0204292 -0.299064 0.558634" material="leaf"/>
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
    <body name="avocado" pos="0.0338047 -0.340581 0.555929" quat="0.999848 -0.00395551 0.0169849 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214737 0.0214737 0.0198316" pos="0 0 -0.00664514" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0145523 0.0145523 0.017738" pos="0 0 0.00873882" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0244768 0.00103976 -0.000907191 0.0477356" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00103976 -0.000907191 0.0477356 0.00415904 -0.00362876 0.0709944" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00415904 -0.00362876 0.0709944 0.00935785 -0.00816472 0.0942533" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
