<mujoco model="family0-39">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0375145 -0.379193 0.646708" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.617548 -0.0796499 -0.529785 0.590684" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.595516 -0.0345647 -0.430392 0.596796" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.3223 -0.000773014 -0.479926 0.35356" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.461171 -0.0497363 -0.383028 0.498979" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.516897 -0.0510192 -0.418527 0.496398" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0550916 0.023 0.001" pos="-0.0348857 -0.325253 0.493306" quat="0.704966 0.704966 0.0549819 0.0549819" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0962246 0.0326301 0.001" pos="0.0507555 -0.36603 0.416261" quat="0.886751 0.442192 -0.076002 0.111187" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0781532 0.0245314 0.001" pos="0.0799107 -0.622468 0.625181" quat="-0.881655 0.432435 -0.144979 0.121107" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0541277 0.0209783 0.001" pos="0.0739663 -0.470005 0.615826" quat="-0.0182334 -0.206148 0.273213 0.939428" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0979411 0.0427906 0.001" pos="0.0437466 -0.580067 0.470718" quat="-0.391067 -0.0484514 -0.0108555 0.919022" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0797071 0.0249994 0.001" pos="0.0948923 -0.437652 0.59079" quat="0.722093 -0.447856 -0.0288536 0.526473" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0537615 0.0173843 0.001" pos="-0.0787511 -0.37948 0.64124" quat="0.209044 0.0897564 0.404577 0.885755" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0628325 0.0307749 0.001" pos="-0.0100895 -0.363553 0.645571" quat="0.249522 0.207871 0.246936 0.91299" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0467096 0.0194989 0.001" pos="-0.035315 -0.684135 0.404288" quat="0.988662 0.0980611 -0.0943194 0.0635317" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0406641 0.0126341 0.001" pos="0.00280162 -0.311084 0.594056" quat="-0.379244 0.0100889 0.280605 0.881665" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0779287 0.035333 0.001" pos="-0.0659735 -0.410894 0.59982" quat="0.319162 -0.0263609 0.421755 0.848271" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0412139 0.0137595 0.001" pos="-0.0700106 -0.649652 0.57963" quat="-0.421736 -0.133552 0.291601 0.848099" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0520256 0.0219996 0.001" pos="0.0181378 -0.627439 0.42642" quat="-0.636775 -0.552325 0.228959 0.486861" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0648673 0.0293013 0.001" pos="-0.0352525 -0.32846 0.630615" quat="-0.806671 0.0178861 0.0374698 0.589541" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0530624 0.0221698 0.001" pos="-0.00936752 -0.479222 0.410524" quat="0.865932 0.48106 0.0626964 0.121703" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.136104 -0.337827 0.3" quat="0.972982 0 0 -0.230882" material="board"/>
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
    <body name="avocado" pos="-0.0261036 -0.377827 0.527498" quat="0.994229 0.0281721 -0.103511 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199278 0.0199278 0.0219094" pos="0 0 -0.00778584" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0132177 0.0132177 0.0194563" pos="0 0 0.0102389" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276952 0.00148646 0.0005979 0.0580939" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00148646 0.0005979 0.0580939 0.00594582 0.0023916 0.0884926" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00594582 0.0023916 0.0884926 0.0133781 0.0053811 0.118891" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
