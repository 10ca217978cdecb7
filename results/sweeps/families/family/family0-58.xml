<mujoco model="family0-58">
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
    <geom name="branch_0" type="capsule" size="0.004" fromto="0.01 -0.5 0.58 -0.0133037 -0.324278 0.698624" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.005" fromto="0.01 -0.5 0.468596 0.0738894 -0.49404 0.424573" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.005" fromto="0.01 -0.5 0.464571 -0.0407451 -0.599787 0.529567" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.005" fromto="0.01 -0.5 0.584338 0.037634 -0.459771 0.55295" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.005" fromto="0.01 -0.5 0.525317 0.0313028 -0.468249 0.50591" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.005" fromto="0.01 -0.5 0.335149 0.049412 -0.600041 0.410081" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.005" fromto="0.01 -0.5 0.454349 0.098881 -0.461643 0.411141" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0453429 0.023 0.001" pos="0.00278018 -0.286266 0.571897" quat="0.705563 0.705563 0.0467033 0.0467033" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0844835 0.0347208 0.001" pos="0.0456398 -0.445359 0.527241" quat="0.995276 0.0435441 -0.0828914 0.0256578" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0415609 0.0168987 0.001" pos="0.0480555 -0.316933 0.476777" quat="0.54289 0.406248 0.43958 0.589069" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0913078 0.0277589 0.001" pos="0.0570877 -0.647974 0.550828" quat="-0.419739 -0.249639 -0.000929825 0.872639" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0718743 0.0258795 0.001" pos="-0.0397973 -0.387798 0.44129" quat="-0.285646 0.0306547 -0.449804 0.845661" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0496384 0.0203572 0.001" pos="-0.0134622 -0.626845 0.401271" quat="0.590879 -0.474769 -0.257151 0.599441" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0797244 0.0242087 0.001" pos="-0.0472817 -0.603939 0.65451" quat="-0.0641513 0.168276 0.355908 0.917005" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0572612 0.026711 0.001" pos="-0.0725108 -0.387682 0.587994" quat="0.384949 -0.168964 0.0961109 0.902235" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0481144 0.0168948 0.001" pos="0.00808109 -0.490254 0.443092" quat="-0.939477 0.211295 0.0935804 0.252944" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0425202 0.0192915 0.001" pos="-0.0478593 -0.638983 0.449129" quat="-0.805202 -0.454117 0.0672334 0.375376" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0692348 0.0274691 0.001" pos="0.0604526 -0.50048 0.622699" quat="0.175836 0.152915 -0.44487 0.864748" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0469894 0.0151557 0.001" pos="0.0222568 -0.657106 0.488262" quat="0.846271 -0.236673 0.0799055 0.470559" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0522657 0.0210379 0.001" pos="0.0284682 -0.585748 0.31341" quat="-0.720886 0.0662666 0.219677 0.653968" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0603286 0.025324 0.001" pos="0.0332523 -0.574816 0.498995" quat="0.992973 -0.10093 -0.0615827 -0.00503414" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.054845 0.0264715 0.001" pos="0.101198 -0.373799 0.465564" quat="-0.787314 -0.553433 0.269959 0.0311501" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.115421 -0.29468 0.3" quat="0.970366 0 0 -0.241639" material="board"/>
    <geom name="spare_0" type="sphere" size="0.001" pos="50 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_1" type="sphere" size="0.001" pos="51 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_2" type="sphere" size="0.001" pos="52 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_3" type="sphere" size="0.001" pos="53 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_4" type="sphere" size="0.001" pos="54 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_5" type="sphere" size="0.001" pos="55 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_6" type="sphere" size="0.001" pos="56 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_7" type="sphere" size="0.001" pos="57 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_8" type="sphere" size="0.001" pos="58 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.00542097 -0.33468 0.590584" quat="0.992581 -0.109146 -0.0535721 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209403 0.0209403 0.0305806" pos="0 0 -0.00239566" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0189867 0.0189867 0.0298258" pos="0 0 0.00315045" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0309763 0.00041935 -0.00148303 0.0566302" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00041935 -0.00148303 0.0566302 0.0016774 -0.00593213 0.082284" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0016774 -0.00593213 0.082284 0.00377415 -0.0133473 0.107938" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.01 -0.1 0.575" xyaxes="-1 -0 0 0 -0.0623783 0.998053" fovy="69.4"/>
  </worldbody>
</mujoco>
