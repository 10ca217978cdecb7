<mujoco model="family0-59">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.000463641 -0.353017 0.692448" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.308655 0.0500115 -0.609736 0.343129" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.39287 0.0320166 -0.381366 0.373319" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.455608 0.0566905 -0.571953 0.496867" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.588515 0.0171488 -0.422699 0.651392" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0498016 0.023 0.001" pos="0.0138226 -0.324647 0.551324" quat="0.705703 0.705703 0.0445357 0.0445357" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0793393 0.0329748 0.001" pos="-0.00573078 -0.403101 0.468888" quat="0.852248 -0.495026 0.0229742 0.167617" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0464663 0.0193769 0.001" pos="0.0244388 -0.50368 0.476416" quat="0.695109 0.445721 0.0417652 0.562505" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0708871 0.0227661 0.001" pos="0.0437279 -0.619562 0.305431" quat="-0.48368 -0.0104048 0.466594 0.740429" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0423372 0.0152468 0.001" pos="0.0849441 -0.515076 0.381414" quat="-0.721225 -0.674616 -0.0542465 0.147598" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0811347 0.0319145 0.001" pos="0.0908905 -0.482144 0.383058" quat="0.639619 0.101147 -0.149845 0.74713" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0797844 0.0244267 0.001" pos="0.06524 -0.309865 0.303888" quat="0.00453922 -0.186016 0.591516 0.784529" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0936362 0.0412902 0.001" pos="-0.0445618 -0.602675 0.609034" quat="-0.682411 0.604 -0.0468461 0.409028" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0852678 0.0281787 0.001" pos="-0.0246261 -0.587324 0.561489" quat="-0.783417 0.55271 -0.271489 0.0840421" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0434157 0.0145094 0.001" pos="0.0110384 -0.436018 0.325612" quat="-0.610793 -0.28174 0.402383 0.621002" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0706682 0.0242438 0.001" pos="-0.0365568 -0.682913 0.34955" quat="-0.493676 -0.282052 0.617677 0.543329" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0979411 0.0342199 0.001" pos="0.0219679 -0.57386 0.319216" quat="0.831705 -0.0952793 0.214761 0.503058" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.064206 0.0309776 0.001" pos="-0.0617007 -0.659826 0.454661" quat="0.963186 0.0845024 0.105935 0.232184" material="leaf"/>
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
    <body name="avocado" pos="0.00784066 -0.367026 0.579633" quat="0.999482 -0.0188349 -0.026097 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188613 0.0188613 0.0184206" pos="0 0 -0.00676315" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0123563 0.0123563 0.0162897" pos="0 0 0.00889401" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0231837 -0.000266 0.00108261 0.0533031" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000266 0.00108261 0.0533031 -0.001064 0.00433046 0.0834225" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.001064 0.00433046 0.0834225 -0.002394 0.00974353 0.113542" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
