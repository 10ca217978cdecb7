<mujoco model="hard-v1-080">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.344881" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.344881 -0.0086121 -0.589509 0.532365" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0086121 -0.589509 0.532365 -0.047501 -0.72276 0.596729" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.047501 -0.72276 0.596729 -0.0606929 -0.833669 0.598455" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.047501 -0.72276 0.596729 -0.0721681 -0.818617 0.608938" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.047501 -0.72276 0.596729 -0.100243 -0.823927 0.61308" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0086121 -0.589509 0.532365 0.0232305 -0.667174 0.656024" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0232305 -0.667174 0.656024 0.0540223 -0.741836 0.725677" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0232305 -0.667174 0.656024 -0.00703308 -0.699291 0.757965" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0086121 -0.589509 0.532365 0.0130308 -0.649316 0.679822" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0130308 -0.649316 0.679822 -0.0204789 -0.65721 0.778638" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0130308 -0.649316 0.679822 0.00116894 -0.724048 0.776204" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0130308 -0.649316 0.679822 -0.0195499 -0.707657 0.762094" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.344881 0.134897 -0.593534 0.587467" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.134897 -0.593534 0.587467 0.176653 -0.643749 0.782945" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.176653 -0.643749 0.782945 0.162421 -0.677154 0.936397" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.176653 -0.643749 0.782945 0.246747 -0.699439 0.884363" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.134897 -0.593534 0.587467 0.308833 -0.599512 0.689853" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.308833 -0.599512 0.689853 0.459159 -0.596275 0.727402" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.308833 -0.599512 0.689853 0.385026 -0.668425 0.800709" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.134897 -0.593534 0.587467 0.204384 -0.550408 0.744733" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.204384 -0.550408 0.744733 0.268404 -0.560397 0.84027" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.204384 -0.550408 0.744733 0.273126 -0.476928 0.828235" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.204384 -0.550408 0.744733 0.30396 -0.547664 0.819891" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.344881 0.0708839 -0.449826 0.481022" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0708839 -0.449826 0.481022 0.0959636 -0.36527 0.531207" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0959636 -0.36527 0.531207 0.11872 -0.333637 0.585751" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0959636 -0.36527 0.531207 0.0991148 -0.322819 0.57639" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0708839 -0.449826 0.481022 0.0759967 -0.425037 0.576874" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0759967 -0.425037 0.576874 0.0586214 -0.41627 0.639173" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0759967 -0.425037 0.576874 0.0587605 -0.377201 0.633764" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0708839 -0.449826 0.481022 0.164349 -0.383055 0.519612" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.164349 -0.383055 0.519612 0.235089 -0.366008 0.550167" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.164349 -0.383055 0.519612 0.228361 -0.34516 0.512267" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.344881 -0.0620928 -0.473526 0.595636" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0620928 -0.473526 0.595636 -0.166835 -0.397185 0.68999" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.166835 -0.397185 0.68999 -0.240374 -0.304787 0.721755" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.166835 -0.397185 0.68999 -0.259448 -0.400835 0.768757" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.166835 -0.397185 0.68999 -0.230207 -0.369902 0.797209" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.0620928 -0.473526 0.595636 -0.0981368 -0.483937 0.787842" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0981368 -0.483937 0.787842 -0.128115 -0.534584 0.904174" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0981368 -0.483937 0.787842 -0.176517 -0.490605 0.89956" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0981368 -0.483937 0.787842 -0.157538 -0.444793 0.909567" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.166835 -0.397185 0.68999 0.0438414 -0.341633 0.685435" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0964538 0.0332484 0.001" pos="0.197358 -0.305504 0.538696" quat="0.969154 -0.107951 -0.000792515 0.221553" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122021 0.05 0.001" pos="0.19426 -0.363347 0.657875" quat="0.915378 -0.110783 -0.352381 -0.160121" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0550926 0.0197908 0.001" pos="0.19809 -0.708762 0.9272" quat="0.184271 -0.423927 -0.111618 -0.8797" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0934694 0.0398913 0.001" pos="-0.231739 -0.528214 0.888616" quat="0.00357261 -0.0156555 0.288294 -0.957407" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.08116 0.0253703 0.001" pos="-0.278646 -0.2992 0.804012" quat="0.0202399 0.521215 0.092519 0.848154" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124452 0.0492402 0.001" pos="0.517809 -0.652462 0.840761" quat="0.757417 -0.369603 -0.328582 -0.426318" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0949436 0.0352519 0.001" pos="-0.140074 -0.557824 0.898362" quat="0.637761 0.1134 -0.530806 -0.546486" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0516615 0.0182497 0.001" pos="0.302476 -0.485956 0.821396" quat="0.782722 0.142446 -0.0433758 0.604296" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.114844 0.04942 0.001" pos="-0.174553 -0.884779 0.562634" quat="0.166991 0.183477 -0.212442 -0.945155" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.113452 0.0369904 0.001" pos="-0.120498 -0.88997 0.721376" quat="0.151994 -0.630916 0.232977 -0.724268" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.124792 0.0431342 0.001" pos="0.480321 -0.625387 0.708116" quat="0.980741 0.149051 0.126085 0.00571457" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.106216 0.036516 0.001" pos="-0.152209 -0.829555 0.54199" quat="0.108581 0.293666 -0.311208 -0.897285" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0788891 0.0261146 0.001" pos="0.142626 -0.399566 0.644087" quat="0.762389 -0.248193 -0.285341 -0.525114" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107953 0.0438068 0.001" pos="-0.00744448 -0.441041 0.706952" quat="0.349687 -0.304587 -0.262388 -0.846226" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.064481 0.0207037 0.001" pos="-0.11599 -0.860348 0.634196" quat="0.160048 -0.339241 0.37897 -0.84598" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0936399 0.0403483 0.001" pos="-0.238941 -0.484216 0.822969" quat="0.710408 0.105171 -0.514696 -0.468346" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0775322 0.0243921 0.001" pos="0.501583 -0.652824 0.672714" quat="0.752515 0.459352 0.0945083 -0.462368" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0636092 0.0221637 0.001" pos="0.000692852 -0.882496 0.59324" quat="0.922512 -0.198545 0.103615 -0.314348" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0719258 0.0269203 0.001" pos="0.138602 -0.708183 0.844682" quat="0.113861 -0.449956 0.527639 -0.711458" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.117224 0.043135 0.001" pos="0.0884866 -0.695638 0.83449" quat="0.916924 0.22452 -0.318544 -0.0858511" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.114054 0.0344109 0.001" pos="-0.101074 -0.87622 0.714786" quat="0.356963 -0.502763 -0.0533811 -0.785466" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0897181 0.0340561 0.001" pos="-0.0887746 -0.46975 0.940619" quat="0.770001 -0.415454 -0.464149 -0.138063" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0670825 0.0289389 0.001" pos="0.497344 -0.523822 0.721933" quat="0.844993 -0.136334 -0.0437058 0.515257" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0750187 0.0258753 0.001" pos="-0.2151 -0.509971 0.920822" quat="0.375153 -0.12743 0.0179043 -0.917988" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0899917 0.0393914 0.001" pos="0.260868 -0.404792 0.460933" quat="0.911533 -0.171651 0.366936 -0.0707153" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0453599 0.015 0.001" pos="-0.0629507 -0.676192 0.719117" quat="0.00733321 -0.00582038 -0.489981 0.871683" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0644042 0.0272144 0.001" pos="-0.0632862 -0.854511 0.526103" quat="0.548879 0.416396 0.34384 -0.638059" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.107547 0.0438754 0.001" pos="0.0643655 -0.225018 0.583341" quat="0.532497 -0.0123406 -0.025773 0.845949" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0968963 0.0390889 0.001" pos="0.31827 -0.736667 0.858537" quat="0.43759 -0.109515 -0.396265 -0.799684" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0627647 0.0245797 0.001" pos="0.181404 -0.304021 0.555053" quat="0.941427 0.195457 0.195201 0.193414" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0727833 0.0313634 0.001" pos="-0.250784 -0.350056 0.839837" quat="0.597479 0.438603 -0.209407 0.637805" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0730742 0.0233948 0.001" pos="0.321109 -0.544187 0.827998" quat="0.952675 0.0379254 -0.182354 -0.240247" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.11917 0.0447902 0.001" pos="0.190128 -0.811054 0.859393" quat="0.60204 0.103335 -0.179958 -0.771029" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.107519 0.0439851 0.001" pos="0.452305 -0.713787 0.714531" quat="0.910214 -0.176674 0.295075 -0.23071" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0630106 0.0282826 0.001" pos="0.329797 -0.717652 0.791882" quat="0.506154 -0.110146 -0.0540259 -0.853673" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0893024 0.0397561 0.001" pos="0.456981 -0.687995 0.713929" quat="0.8529 0.143668 -0.0833551 -0.494947" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0630812 0.0268504 0.001" pos="0.385401 -0.744642 0.783755" quat="0.696407 0.131971 0.0222837 -0.705056" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0746397 0.0228083 0.001" pos="-0.077931 -0.830248 0.518394" quat="0.235798 0.567954 -0.0191728 -0.788327" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0536523 0.0164552 0.001" pos="0.0974844 -0.325816 0.616727" quat="0.813477 0.32425 0.254599 0.41024" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0809995 0.0311896 0.001" pos="0.229044 -0.639136 0.863015" quat="0.604352 -0.091878 -0.27764 -0.741103" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0916956 0.0282281 0.001" pos="-0.191701 -0.837951 0.66621" quat="0.0397037 -0.264257 0.104768 -0.957922" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.115327 0.05 0.001" pos="-0.165056 -0.621158 0.809789" quat="0.529514 0.114087 0.0273996 -0.840148" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0671679 0.0203454 0.001" pos="0.0406674 -0.79312 0.7557" quat="0.845487 -0.159697 0.233151 -0.453088" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0418363 0.015 0.001" pos="0.107718 -0.733767 0.742471" quat="0.959206 0.228685 -0.129042 0.104766" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.107958 0.0465329 0.001" pos="0.347528 -0.449472 0.741177" quat="0.935465 0.0729512 0.291801 0.185569" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.108468 0.0342732 0.001" pos="-0.122863 -0.678508 0.736436" quat="0.0550583 0.000457254 -0.11504 0.991834" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0526581 0.0188344 0.001" pos="-0.0932415 -0.800932 0.63552" quat="0.435789 -0.0859161 -0.50073 -0.74295" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0664347 0.0236363 0.001" pos="-0.317265 -0.319877 0.743929" quat="0.113531 -0.122514 -0.147141 -0.974911" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.122191 0.0375571 0.001" pos="0.358884 -0.42198 0.822752" quat="0.557498 -0.623995 -0.416527 0.355431" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.11708 0.0383843 0.001" pos="0.410772 -0.547493 0.742197" quat="0.926425 0.214669 0.301451 -0.0691518" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.1227 0.05 0.001" pos="0.132457 -0.652585 0.933516" quat="0.0903439 0.508595 -0.100575 0.850326" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0477419 0.0173217 0.001" pos="0.0318009 -0.62723 0.715926" quat="0.78478 0.000222938 -0.403915 0.470077" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0577667 0.0224017 0.001" pos="-0.274554 -0.347792 0.749157" quat="0.0535769 -0.282283 0.0526032 -0.956388" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0924987 0.0293392 0.001" pos="0.0547535 -0.711961 0.83966" quat="0.916961 -0.069172 -0.389583 -0.0512185" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10487 0.0432586 0.001" pos="0.212775 -0.302625 0.579077" quat="0.938796 -0.31048 -0.103156 0.107811" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0751892 0.0322776 0.001" pos="0.0572406 -0.792392 0.760219" quat="0.834056 -0.338386 0.24547 -0.359987" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0574153 0.0204568 0.001" pos="-0.061591 -0.884976 0.617874" quat="0.748247 0.454977 -0.282377 -0.391646" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.121689 0.0406598 0.001" pos="-0.0673641 -0.924189 0.700659" quat="0.441664 -0.529651 0.0215665 -0.723835" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100412 0.0359943 0.001" pos="-0.121547 -0.448133 0.991724" quat="0.853701 0.0966585 -0.437695 0.265094" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0722661 0.0265467 0.001" pos="0.227337 -0.509145 0.88252" quat="0.171381 -0.592468 -0.168399 -0.768929" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0463822 0.015 0.001" pos="-0.168881 -0.439754 0.93308" quat="0.725155 0.190666 -0.211707 0.626879" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0821946 0.034475 0.001" pos="0.294117 -0.680231 0.819874" quat="0.336252 -0.289433 -0.269197 -0.854807" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0472807 0.015 0.001" pos="0.264672 -0.49416 0.811968" quat="0.723744 -0.213518 -0.453379 0.474397" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0964306 0.0396932 0.001" pos="-0.017951 -0.505288 0.897839" quat="0.772346 0.564525 -0.236437 0.169974" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.10307 0.0348857 0.001" pos="0.0889241 -0.692837 0.825799" quat="0.811666 -0.496053 -0.276278 -0.137117" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0817576 0.0252749 0.001" pos="-0.298036 -0.331979 0.744793" quat="0.230541 -0.169307 -0.0252365 0.957888" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0551541 0.0203147 0.001" pos="0.317483 -0.483048 0.815147" quat="0.777096 0.286145 0.15506 0.538702" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0552379 0.0245749 0.001" pos="0.485603 -0.552736 0.77389" quat="0.83092 0.116305 -0.343984 0.421569" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0949898 0.0356093 0.001" pos="-0.10496 -0.548103 0.908612" quat="0.746403 -0.114679 -0.374831 -0.537804" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0995001 0.0329069 0.001" pos="0.233982 -0.382431 0.791146" quat="0.624969 0.0506446 0.195693 0.754024" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0790674 0.0311354 0.001" pos="-0.313663 -0.337379 0.750216" quat="0.192711 -0.0703987 -0.681655 -0.70232" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0673523 0.0285095 0.001" pos="0.0950622 -0.720995 0.930458" quat="0.292562 0.00472982 -0.0918351 -0.951815" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0407742 0.015 0.001" pos="-0.220737 -0.334302 0.732322" quat="0.538157 0.0171813 0.179758 0.823273" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0821446 0.0350445 0.001" pos="-0.232695 -0.557165 0.864418" quat="0.279898 0.276552 -0.437837 -0.808378" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0767252 0.0289995 0.001" pos="0.511568 -0.586004 0.652828" quat="0.865039 -0.193373 0.433785 0.161693" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0501485 0.0197082 0.001" pos="0.353854 -0.524577 0.784935" quat="0.8553 0.389082 0.337969 0.0534263" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0846675 0.0305277 0.001" pos="0.0643814 -0.761747 0.784355" quat="0.839241 -0.38408 -0.00739482 -0.38484" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0628426 0.0219169 0.001" pos="0.297179 -0.555984 0.805793" quat="0.941825 -0.147806 -0.13247 -0.271239" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124101 0.0431695 0.001" pos="0.12526 -0.77873 0.790789" quat="0.879847 -0.410454 0.0199803 -0.238742" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.110835 0.0404939 0.001" pos="-0.274007 -0.475453 0.884537" quat="0.116327 0.0291095 0.209798 -0.970363" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121534 0.0433292 0.001" pos="0.0262591 -0.877504 0.643739" quat="0.883538 -0.212253 -0.0646233 -0.412471" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115938 0.05 0.001" pos="-0.229444 -0.384609 0.818302" quat="0.349663 0.016983 0.434139 0.830042" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0402373 0.0160323 0.001" pos="-0.279668 -0.363764 0.776161" quat="0.0993363 -0.130645 0.221963 0.961143" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.103078 0.038527 0.001" pos="0.196097 -0.274458 0.542402" quat="0.900635 0.322773 0.170267 0.235975" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0734951 0.0325523 0.001" pos="0.0238637 -0.768432 0.71973" quat="0.823062 -0.048675 0.122564 -0.552429" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109245 0.0401132 0.001" pos="0.0917922 -0.766422 0.760774" quat="0.903307 -0.19663 -0.0926433 -0.369853" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0727826 0.0326699 0.001" pos="-0.162993 -0.389937 0.840007" quat="0.757947 -0.464672 -0.340052 -0.306529" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0489036 0.0212008 0.001" pos="0.35455 -0.562631 0.784009" quat="0.898005 -0.302598 0.318581 -0.0229871" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0930488 0.0293637 0.001" pos="-0.228501 -0.359432 0.856621" quat="0.683127 0.346675 -0.417228 0.488953" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.109712 0.0379872 0.001" pos="0.221481 -0.238791 0.454844" quat="0.636115 -0.307312 0.0250193 0.707312" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.113707 0.0490941 0.001" pos="0.308227 -0.557915 0.907305" quat="0.826597 -0.135738 -0.40798 -0.363133" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.089108 0.0392806 0.001" pos="0.313717 -0.73713 0.81974" quat="0.780874 0.525422 0.0540902 -0.333528" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0608647 0.0233605 0.001" pos="0.115589 -0.352485 0.643435" quat="0.542415 -0.561216 -0.228482 -0.58191" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0786897 0.0304724 0.001" pos="0.487976 -0.604549 0.64491" quat="0.868466 0.183252 0.43881 -0.14011" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.108572 0.0397082 0.001" pos="-0.174235 -0.855304 0.549723" quat="0.138806 0.260285 -0.0618355 -0.953499" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0847495 0.0297028 0.001" pos="0.457503 -0.509902 0.735927" quat="0.844407 -0.0826 -0.167214 0.502188" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0602506 0.0186276 0.001" pos="-0.0482416 -0.715589 0.734226" quat="0.463376 -0.0332107 0.0655656 -0.883109" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0908257 0.0341126 0.001" pos="0.324828 -0.492683 0.785117" quat="0.914469 0.239314 0.153211 0.288101" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.122502 0.0391394 0.001" pos="0.183568 -0.814783 0.918591" quat="0.495208 -0.186186 0.0392257 -0.847682" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122869 0.05 0.001" pos="-0.0862542 -0.774496 0.766636" quat="0.488793 0.0716632 -0.141714 -0.857824" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0836191 0.0290086 0.001" pos="0.419571 -0.752101 0.761585" quat="0.777116 0.266893 0.0606152 -0.566732" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0816234 0.0345794 0.001" pos="-0.0677751 -0.878782 0.670448" quat="0.640501 -0.204505 -0.381386 -0.634414" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0466241 0.015 0.001" pos="0.31552 -0.596643 0.824028" quat="0.813284 0.469955 -0.0351737 -0.341283" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0894774 0.035366 0.001" pos="0.0503135 -0.357373 0.6581" quat="0.206106 -0.475506 -0.0816912 -0.851318" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.111898 0.0392826 0.001" pos="-0.200608 -0.449321 0.962319" quat="0.312673 0.337893 0.177159 0.869873" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.124976 0.0472239 0.001" pos="-0.017765 -0.529045 0.671426" quat="0.320906 -0.352369 0.462154 -0.747843" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0438054 0.0193748 0.001" pos="0.269475 -0.342847 0.508464" quat="0.890125 -0.00733754 0.396507 0.224511" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0554321 0.0229404 0.001" pos="-0.231558 -0.459872 0.872754" quat="0.23276 -0.1175 0.0790546 0.962168" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.10186 0.0427926 0.001" pos="-0.112299 -0.877844 0.503367" quat="0.498075 0.176404 0.606375 -0.594233" material="leaf"/>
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
    <geom name="spare_20" type="sphere" size="0.001" pos="70 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_21" type="sphere" size="0.001" pos="71 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_22" type="sphere" size="0.001" pos="72 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_23" type="sphere" size="0.001" pos="73 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_24" type="sphere" size="0.001" pos="74 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_25" type="sphere" size="0.001" pos="75 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_26" type="sphere" size="0.001" pos="76 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_27" type="sphere" size="0.001" pos="77 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_28" type="sphere" size="0.001" pos="78 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_29" type="sphere" size="0.001" pos="79 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_30" type="sphere" size="0.001" pos="80 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_31" type="sphere" size="0.001" pos="81 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_32" type="sphere" size="0.001" pos="82 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_33" type="sphere" size="0.001" pos="83 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_34" type="sphere" size="0.001" pos="84 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_35" type="sphere" size="0.001" pos="85 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_36" type="sphere" size="0.001" pos="86 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_37" type="sphere" size="0.001" pos="87 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_38" type="sphere" size="0.001" pos="88 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_39" type="sphere" size="0.001" pos="89 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_40" type="sphere" size="0.001" pos="90 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_41" type="sphere" size="0.001" pos="91 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_42" type="sphere" size="0.001" pos="92 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_43" type="sphere" size="0.001" pos="93 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_44" type="sphere" size="0.001" pos="94 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_45" type="sphere" size="0.001" pos="95 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_46" type="sphere" size="0.001" pos="96 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_47" type="sphere" size="0.001" pos="97 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_48" type="sphere" size="0.001" pos="98 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_49" type="sphere" size="0.001" pos="99 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_50" type="sphere" size="0.001" pos="100 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_51" type="sphere" size="0.001" pos="101 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_52" type="sphere" size="0.001" pos="102 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_53" type="sphere" size="0.001" pos="103 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_54" type="sphere" size="0.001" pos="104 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_55" type="sphere" size="0.001" pos="105 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_56" type="sphere" size="0.001" pos="106 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_57" type="sphere" size="0.001" pos="107 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_58" type="sphere" size="0.001" pos="108 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_59" type="sphere" size="0.001" pos="109 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_60" type="sphere" size="0.001" pos="110 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_61" type="sphere" size="0.001" pos="111 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_62" type="sphere" size="0.001" pos="112 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_63" type="sphere" size="0.001" pos="113 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_64" type="sphere" size="0.001" pos="114 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_65" type="sphere" size="0.001" pos="115 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_66" type="sphere" size="0.001" pos="116 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_67" type="sphere" size="0.001" pos="117 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_68" type="sphere" size="0.001" pos="118 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_69" type="sphere" size="0.001" pos="119 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_70" type="sphere" size="0.001" pos="120 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_71" type="sphere" size="0.001" pos="121 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_72" type="sphere" size="0.001" pos="122 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_73" type="sphere" size="0.001" pos="123 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_74" type="sphere" size="0.001" pos="124 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_75" type="sphere" size="0.001" pos="125 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_76" type="sphere" size="0.001" pos="126 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_77" type="sphere" size="0.001" pos="127 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_78" type="sphere" size="0.001" pos="128 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_79" type="sphere" size="0.001" pos="129 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_80" type="sphere" size="0.001" pos="130 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_81" type="sphere" size="0.001" pos="131 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_82" type="sphere" size="0.001" pos="132 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_83" type="sphere" size="0.001" pos="133 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_84" type="sphere" size="0.001" pos="134 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_85" type="sphere" size="0.001" pos="135 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_86" type="sphere" size="0.001" pos="136 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_87" type="sphere" size="0.001" pos="137 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_88" type="sphere" size="0.001" pos="138 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_89" type="sphere" size="0.001" pos="139 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_90" type="sphere" size="0.001" pos="140 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_91" type="sphere" size="0.001" pos="141 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_92" type="sphere" size="0.001" pos="142 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_93" type="sphere" size="0.001" pos="143 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_94" type="sphere" size="0.001" pos="144 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_95" type="sphere" size="0.001" pos="145 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_96" type="sphere" size="0.001" pos="146 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_97" type="sphere" size="0.001" pos="147 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_98" type="sphere" size="0.001" pos="148 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_99" type="sphere" size="0.001" pos="149 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_100" type="sphere" size="0.001" pos="150 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_101" type="sphere" size="0.001" pos="151 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_102" type="sphere" size="0.001" pos="152 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_103" type="sphere" size="0.001" pos="153 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_104" type="sphere" size="0.001" pos="154 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_105" type="sphere" size="0.001" pos="155 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_106" type="sphere" size="0.001" pos="156 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_107" type="sphere" size="0.001" pos="157 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_108" type="sphere" size="0.001" pos="158 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_109" type="sphere" size="0.001" pos="159 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_110" type="sphere" size="0.001" pos="160 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_111" type="sphere" size="0.001" pos="161 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_112" type="sphere" size="0.001" pos="162 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_113" type="sphere" size="0.001" pos="163 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_114" type="sphere" size="0.001" pos="164 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_115" type="sphere" size="0.001" pos="165 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_116" type="sphere" size="0.001" pos="166 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_117" type="sphere" size="0.001" pos="167 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_118" type="sphere" size="0.001" pos="168 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_119" type="sphere" size="0.001" pos="169 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_120" type="sphere" size="0.001" pos="170 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_121" type="sphere" size="0.001" pos="171 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_122" type="sphere" size="0.001" pos="172 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_123" type="sphere" size="0.001" pos="173 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_124" type="sphere" size="0.001" pos="174 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_125" type="sphere" size="0.001" pos="175 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_126" type="sphere" size="0.001" pos="176 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_127" type="sphere" size="0.001" pos="177 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_128" type="sphere" size="0.001" pos="178 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_129" type="sphere" size="0.001" pos="179 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_130" type="sphere" size="0.001" pos="180 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_131" type="sphere" size="0.001" pos="181 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_132" type="sphere" size="0.001" pos="182 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_133" type="sphere" size="0.001" pos="183 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_134" type="sphere" size="0.001" pos="184 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_135" type="sphere" size="0.001" pos="185 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_136" type="sphere" size="0.001" pos="186 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_137" type="sphere" size="0.001" pos="187 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_138" type="sphere" size="0.001" pos="188 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_139" type="sphere" size="0.001" pos="189 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_140" type="sphere" size="0.001" pos="190 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_141" type="sphere" size="0.001" pos="191 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_142" type="sphere" size="0.001" pos="192 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_143" type="sphere" size="0.001" pos="193 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_144" type="sphere" size="0.001" pos="194 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_145" type="sphere" size="0.001" pos="195 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_146" type="sphere" size="0.001" pos="196 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_147" type="sphere" size="0.001" pos="197 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_148" type="sphere" size="0.001" pos="198 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_149" type="sphere" size="0.001" pos="199 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_150" type="sphere" size="0.001" pos="200 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_151" type="sphere" size="0.001" pos="201 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_152" type="sphere" size="0.001" pos="202 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_153" type="sphere" size="0.001" pos="203 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_154" type="sphere" size="0.001" pos="204 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_155" type="sphere" size="0.001" pos="205 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_156" type="sphere" size="0.001" pos="206 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_157" type="sphere" size="0.001" pos="207 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_158" type="sphere" size="0.001" pos="208 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_159" type="sphere" size="0.001" pos="209 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_160" type="sphere" size="0.001" pos="210 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_161" type="sphere" size="0.001" pos="211 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_162" type="sphere" size="0.001" pos="212 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_163" type="sphere" size="0.001" pos="213 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_164" type="sphere" size="0.001" pos="214 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_165" type="sphere" size="0.001" pos="215 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_166" type="sphere" size="0.001" pos="216 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_167" type="sphere" size="0.001" pos="217 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_168" type="sphere" size="0.001" pos="218 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0490858 -0.386337 0.577854" quat="0.992011 -0.112359 -0.0573574 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222929 0.0222929 0.0336444" pos="0 0 -0.00480048" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018718 0.018718 0.032132" pos="0 0 0.00631296" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0364449 0.000845424 0.00216947 0.062536" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000845424 0.00216947 0.062536 0.0033817 0.00867786 0.0886271" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0033817 0.00867786 0.0886271 0.00760881 0.0195252 0.114718" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0542504 0.00188489 0.555924" xyaxes="-0.999912 0.0133021 0 0.000750145 0.0563882 0.998409" fovy="69.4"/>
  </worldbody>
</mujoco>
