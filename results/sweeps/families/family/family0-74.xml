<mujoco model="family0-74">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 0.062889 -0.348362 0.632796" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.471627 0.0917137 -0.605823 0.460792" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.383282 -0.0399419 -0.464504 0.404945" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.483919 -0.0304601 -0.43024 0.520951" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0511833 0.023 0.001" pos="0.0224593 -0.30751 0.469486" quat="0.705609 0.705609 0.045999 0.045999" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0938821 0.0340932 0.001" pos="-0.0744345 -0.579846 0.619663" quat="-0.6513 -0.470297 0.461979 0.375772" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0892214 0.0318731 0.001" pos="-0.0028475 -0.545385 0.364433" quat="-0.799896 -0.131177 0.080665 0.580045" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0742353 0.0298701 0.001" pos="0.0963119 -0.481203 0.530467" quat="-0.174264 0.000799922 -0.0375585 0.983982" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0752622 0.0325196 0.001" pos="0.0526376 -0.66244 0.326582" quat="-0.172654 0.0296363 -0.0655218 0.982354" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0969327 0.0373994 0.001" pos="-0.0263674 -0.360161 0.652825" quat="0.887185 -0.169184 -0.0141215 0.429046" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0901615 0.0312684 0.001" pos="0.107261 -0.630444 0.533777" quat="-0.804983 -0.107613 0.299929 0.500464" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0523747 0.0218309 0.001" pos="-0.055859 -0.461223 0.469199" quat="0.737846 0.0458917 0.358109 0.570294" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0599686 0.0220539 0.001" pos="-0.0798688 -0.573475 0.546304" quat="-0.82431 -0.436094 -0.0108115 0.360857" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0500448 0.0248741 0.001" pos="-0.0667184 -0.589467 0.405655" quat="0.0644427 -0.00359609 -0.472544 0.878941" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0853503 0.0324304 0.001" pos="-0.0158417 -0.568363 0.322144" quat="0.26796 0.111655 -0.514897 0.806605" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0459513 0.0215488 0.001" pos="0.0769866 -0.588054 0.380158" quat="0.876148 0.397068 0.272517 0.0209029" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0820323 0.0273209 0.001" pos="0.0950947 -0.509875 0.42767" quat="0.765655 0.612284 -0.016715 0.196473" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0592726 0.024718 0.001" pos="0.040988 -0.338889 0.641957" quat="0.243294 -0.052574 -0.625935 0.739087" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0428552 0.0171536 0.001" pos="0.0717115 -0.445654 0.612478" quat="0.77898 0.523372 0.136763 0.317123" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0814934 -0.307919 0.3" quat="0.921583 0 0 -0.388181" material="board"/>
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
    <body name="avocado" pos="0.0285066 -0.347919 0.51426" quat="0.996706 -0.00397807 0.0810048 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223163 0.0223163 0.0294496" pos="0 0 -0.00247585" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0200937 0.0200937 0.0286695" pos="0 0 0.00325592" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0299254 0.00164341 -0.000156131 0.060792" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00164341 -0.000156131 0.060792 0.00657366 -0.000624523 0.0916586" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00657366 -0.000624523 0.0916586 0.0147907 -0.00140518 0.122525" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
