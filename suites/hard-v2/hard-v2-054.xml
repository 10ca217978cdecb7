<mujoco model="hard-v2-054">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.352743" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.352743 -0.0663363 -0.440127 0.513177" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0663363 -0.440127 0.513177 -0.0642573 -0.33937 0.620632" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0642573 -0.33937 0.620632 -0.0320162 -0.292193 0.717096" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0642573 -0.33937 0.620632 -0.0955382 -0.263574 0.660673" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0663363 -0.440127 0.513177 -0.0821671 -0.382407 0.618639" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0821671 -0.382407 0.618639 -0.093971 -0.376765 0.696484" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0821671 -0.382407 0.618639 -0.0663451 -0.322528 0.665794" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0821671 -0.382407 0.618639 -0.0917278 -0.374366 0.697933" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.352743 -0.0924905 -0.531627 0.558917" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0924905 -0.531627 0.558917 -0.192566 -0.604288 0.672918" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.192566 -0.604288 0.672918 -0.237396 -0.599569 0.763772" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.192566 -0.604288 0.672918 -0.263873 -0.690899 0.742769" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0924905 -0.531627 0.558917 -0.142234 -0.570332 0.725697" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.142234 -0.570332 0.725697 -0.221549 -0.578757 0.815159" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.142234 -0.570332 0.725697 -0.186493 -0.625126 0.823127" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0924905 -0.531627 0.558917 -0.126773 -0.57444 0.690315" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.126773 -0.57444 0.690315 -0.122028 -0.584687 0.779446" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.126773 -0.57444 0.690315 -0.18041 -0.603135 0.755682" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.352743 -0.0150934 -0.602522 0.553455" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0150934 -0.602522 0.553455 -0.0359884 -0.625686 0.723017" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0359884 -0.625686 0.723017 0.00121876 -0.647312 0.842873" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.0359884 -0.625686 0.723017 -0.00406691 -0.626354 0.836997" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0150934 -0.602522 0.553455 -0.0283906 -0.722318 0.625586" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0283906 -0.722318 0.625586 -0.0774385 -0.785853 0.699029" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0283906 -0.722318 0.625586 -0.0601746 -0.777957 0.703986" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0283906 -0.722318 0.625586 -0.0871189 -0.795134 0.663807" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.352743 0.0975836 -0.595685 0.558684" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0975836 -0.595685 0.558684 0.264893 -0.64166 0.644949" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.264893 -0.64166 0.644949 0.330691 -0.709546 0.741895" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.264893 -0.64166 0.644949 0.401946 -0.629828 0.710813" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0975836 -0.595685 0.558684 0.182737 -0.727302 0.66289" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.182737 -0.727302 0.66289 0.194875 -0.809085 0.756523" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.182737 -0.727302 0.66289 0.2956 -0.776007 0.723873" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0975836 -0.595685 0.558684 0.223765 -0.639955 0.618426" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.223765 -0.639955 0.618426 0.318195 -0.701995 0.63145" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.223765 -0.639955 0.618426 0.300136 -0.6869 0.640507" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.352743 0.0707257 -0.433459 0.601922" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0707257 -0.433459 0.601922 0.0861269 -0.457403 0.768637" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0861269 -0.457403 0.768637 0.0887539 -0.416323 0.870303" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0861269 -0.457403 0.768637 0.0830759 -0.418688 0.881105" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0707257 -0.433459 0.601922 0.132049 -0.328838 0.722109" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.132049 -0.328838 0.722109 0.158267 -0.287138 0.742803" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.132049 -0.328838 0.722109 0.133189 -0.284984 0.746656" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0707257 -0.433459 0.601922 0.18224 -0.295401 0.714833" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.18224 -0.295401 0.714833 0.185214 -0.284969 0.720514" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.18224 -0.295401 0.714833 0.187902 -0.284413 0.716639" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.0427153 -0.307849 0.685085 0.00548553 -0.344591 0.686944" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0796381 0.034371 0.001" pos="-0.0924295 -0.335346 0.752588" quat="0.285129 -0.5371 -0.314355 -0.728976" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0557138 0.0220322 0.001" pos="0.298658 -0.706316 0.697606" quat="0.650261 -0.43405 -0.316325 -0.537308" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0612117 0.0205317 0.001" pos="-0.135334 -0.786993 0.695173" quat="0.0584391 0.0590679 -0.0177944 -0.996383" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0876564 0.030124 0.001" pos="0.345265 -0.696678 0.736719" quat="0.884819 0.249561 -0.022999 0.392791" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0766164 0.0313782 0.001" pos="-0.0583883 -0.341478 0.753656" quat="0.523763 -0.521955 -0.382206 -0.554214" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0428468 0.0182222 0.001" pos="0.043839 -0.618162 0.812614" quat="0.959482 0.192006 0.0146757 0.205701" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.104491 0.0427383 0.001" pos="-0.150006 -0.254426 0.56076" quat="0.350466 -0.259828 0.254483 0.863077" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104483 0.032858 0.001" pos="-0.282276 -0.562861 0.828489" quat="0.21081 0.126561 0.0697108 0.96679" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0727264 0.0263262 0.001" pos="0.0601944 -0.248523 0.726283" quat="0.286317 -0.0594069 0.0922583 0.951831" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.101567 0.0379826 0.001" pos="0.293523 -0.681481 0.765189" quat="0.849527 0.171528 -0.292381 0.404223" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0511061 0.022422 0.001" pos="0.134465 -0.450523 0.903632" quat="0.91964 0.001947 -0.274713 -0.280697" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.10753 0.0380696 0.001" pos="0.0160601 -0.337572 0.717016" quat="0.961441 0.0970749 -0.172103 0.191278" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.108357 0.0462896 0.001" pos="0.0526385 -0.300324 0.657459" quat="0.985769 0.125443 0.0321805 0.10718" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119744 0.0458792 0.001" pos="-0.0291757 -0.35373 0.863838" quat="0.284669 -0.00278869 -0.0975917 0.953641" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0832706 0.0369765 0.001" pos="-0.216072 -0.574086 0.790053" quat="0.0836142 0.141299 -0.264033 0.950437" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102159 0.0400568 0.001" pos="0.177131 -0.35385 0.835273" quat="0.93852 0.00289878 0.00930416 0.345088" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0827599 0.0350332 0.001" pos="-0.0722377 -0.666656 0.780589" quat="0.869797 -0.02801 -0.0486818 -0.490202" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0492428 0.0191443 0.001" pos="0.29087 -0.745525 0.777207" quat="0.432281 -0.056612 -0.541641 -0.718717" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108084 0.0353596 0.001" pos="0.0865701 -0.569133 0.807304" quat="0.941502 0.151763 -0.012729 0.300634" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0839137 0.0274099 0.001" pos="-0.0908633 -0.472905 0.693458" quat="0.661638 -0.226252 0.000906306 -0.714873" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.104301 0.0373408 0.001" pos="-0.0909028 -0.690726 0.879291" quat="0.308133 -0.241145 -0.0536582 -0.918708" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0726952 0.025927 0.001" pos="0.0401725 -0.347074 0.862736" quat="0.433991 0.254992 0.488865 0.71249" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.121158 0.0498343 0.001" pos="-0.116939 -0.73453 0.805943" quat="0.837411 0.122528 -0.103988 -0.522415" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0447594 0.0198359 0.001" pos="0.270027 -0.731235 0.631893" quat="0.568846 -0.395699 0.34207 -0.634684" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0896392 0.0363345 0.001" pos="-0.249273 -0.546792 0.708683" quat="0.213979 -0.0692066 0.0492062 0.97314" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0641479 0.0254178 0.001" pos="0.447125 -0.69369 0.698773" quat="0.877229 0.125986 0.0202354 -0.462804" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0650407 0.0273749 0.001" pos="0.322046 -0.770195 0.652065" quat="0.918716 0.128854 0.358924 -0.102619" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0475285 0.015 0.001" pos="-0.0682186 -0.738955 0.730585" quat="0.265399 0.607175 0.00306175 0.748927" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0888377 0.0293324 0.001" pos="0.140484 -0.329527 0.853502" quat="0.84886 -0.171193 -0.0406664 0.498474" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110257 0.0379539 0.001" pos="-0.160344 -0.244676 0.655147" quat="0.355157 -0.0758947 -0.137005 0.921593" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0436102 0.0174855 0.001" pos="-0.0674929 -0.772702 0.755272" quat="0.32481 0.692347 -0.133662 0.630309" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0743699 0.0309493 0.001" pos="0.387837 -0.67974 0.76732" quat="0.776953 -0.108971 -0.470549 -0.403799" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0889057 0.0304952 0.001" pos="0.397721 -0.648279 0.792391" quat="0.843982 0.332031 -0.130312 0.400586" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.10196 0.0365539 0.001" pos="-0.175563 -0.825197 0.648998" quat="0.266087 0.0985658 0.500921 -0.817656" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111286 0.0430755 0.001" pos="0.30294 -0.796066 0.848339" quat="0.551209 -0.474582 -0.442189 -0.524795" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.118976 0.0499863 0.001" pos="0.0316042 -0.777785 0.844671" quat="0.778287 -0.0875711 0.0610032 -0.618773" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0633235 0.0213414 0.001" pos="-0.0191572 -0.375566 0.707544" quat="0.918832 0.337252 -0.185722 0.0866956" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0612672 0.023604 0.001" pos="-0.00342115 -0.346648 0.761612" quat="0.709438 -0.431507 -0.0849788 -0.550708" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104422 0.0454521 0.001" pos="0.426254 -0.751275 0.686402" quat="0.945704 -0.127084 0.251291 -0.162318" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0859182 0.0279891 0.001" pos="0.107555 -0.820034 0.805916" quat="0.0373268 -0.256859 0.0712354 -0.963097" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.107892 0.0471141 0.001" pos="-0.162582 -0.317541 0.723434" quat="0.0428325 -0.384039 -0.0226277 -0.922045" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0741978 0.0314846 0.001" pos="-0.206922 -0.678877 0.722043" quat="0.536669 0.177639 0.00608373 -0.82486" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0924654 0.0410526 0.001" pos="0.080673 -0.577616 0.855106" quat="0.887431 0.297179 0.0309846 0.350985" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106073 0.036707 0.001" pos="-0.0221505 -0.889009 0.679045" quat="0.804793 -0.0638235 0.156959 -0.568857" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0822559 0.0349866 0.001" pos="-0.203012 -0.716823 0.795243" quat="0.638075 0.0890713 0.119213 -0.755457" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.117403 0.0364026 0.001" pos="0.0306524 -0.517343 0.950527" quat="0.541691 -0.0910802 -0.379595 -0.744435" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0416162 0.015 0.001" pos="-0.220258 -0.525474 0.817626" quat="0.537367 0.3077 0.133903 0.77371" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0406877 0.015 0.001" pos="-0.222216 -0.649303 0.790842" quat="0.320189 0.152167 0.0948767 -0.930227" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.111534 0.039556 0.001" pos="0.405211 -0.657352 0.824849" quat="0.730618 -0.214327 -0.570294 -0.308263" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.123578 0.05 0.001" pos="-0.205432 -0.716055 0.720567" quat="0.517921 0.264821 -0.095115 -0.807825" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0764632 0.0339503 0.001" pos="-0.0337651 -0.263141 0.607821" quat="0.81462 -0.158265 0.253913 0.496864" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106232 0.0407083 0.001" pos="0.0348582 -0.218427 0.722191" quat="0.29288 -0.0931414 0.0421835 0.950666" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.11386 0.0370202 0.001" pos="-0.34966 -0.681834 0.656275" quat="0.0706896 0.253563 -0.0615609 -0.962766" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0428902 0.0183952 0.001" pos="-0.050747 -0.820923 0.669125" quat="0.665538 0.281383 -0.0586341 -0.6888" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0498657 0.0174252 0.001" pos="0.300988 -0.677587 0.577775" quat="0.880881 -0.033505 0.463564 -0.0896418" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0892444 0.0370809 0.001" pos="-0.0413025 -0.887259 0.680563" quat="0.84116 -0.110478 -0.0261005 -0.528738" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0892212 0.0302124 0.001" pos="0.281154 -0.871377 0.71302" quat="0.72416 -0.0543776 0.0512491 -0.685572" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106569 0.0439672 0.001" pos="-0.0995348 -0.711243 0.835979" quat="0.340036 -0.200887 -0.0410289 -0.917789" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0899012 0.0292336 0.001" pos="-0.277337 -0.587525 0.802506" quat="0.112985 0.0226828 0.0226238 0.99308" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0413407 0.0174575 0.001" pos="-0.0261564 -0.335022 0.700436" quat="0.930007 0.0109216 -0.358353 -0.0809436" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0686435 0.0298538 0.001" pos="0.0850235 -0.229512 0.706666" quat="0.400627 -0.227112 0.0964736 0.88239" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0616644 0.0221574 0.001" pos="0.29819 -0.789847 0.798529" quat="0.704025 -0.167844 -0.629558 -0.282548" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.101753 0.041402 0.001" pos="0.0152512 -0.737038 0.821904" quat="0.707286 -0.355379 0.16573 -0.588206" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0773921 0.0234289 0.001" pos="-0.250737 -0.564736 0.812969" quat="0.239575 0.119492 -0.031358 0.962986" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.099313 0.041872 0.001" pos="0.265257 -0.288997 0.708995" quat="0.987187 -0.0767211 0.138084 0.0225606" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0535091 0.0208744 0.001" pos="-0.0927482 -0.798318 0.59653" quat="0.455804 0.264674 0.376135 -0.762046" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0520571 0.0163852 0.001" pos="-0.0309432 -0.232699 0.69102" quat="0.55896 -0.474863 -0.321277 0.599041" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0977034 0.042271 0.001" pos="0.177851 -0.749144 0.841974" quat="0.473439 0.458132 -0.281163 0.697795" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0751847 0.030074 0.001" pos="-0.336631 -0.654939 0.720784" quat="0.0579141 -0.0845277 -0.555942 0.824881" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0583527 0.0187456 0.001" pos="0.170425 -0.77792 0.814753" quat="0.403887 0.419253 -0.30769 0.752615" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.098969 0.0416196 0.001" pos="0.442897 -0.537863 0.668677" quat="0.853579 -0.118782 0.112232 0.494669" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0661366 0.0268086 0.001" pos="0.166005 -0.229147 0.686586" quat="0.739428 0.0305422 0.487642 0.463162" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.050079 0.0151909 0.001" pos="0.138237 -0.826347 0.735843" quat="0.29392 -0.0236189 0.0372874 -0.95481" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0913976 0.0388527 0.001" pos="-0.0277859 -0.232955 0.610142" quat="0.775191 0.208781 0.305285 0.512143" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.123525 0.05 0.001" pos="0.463831 -0.745492 0.689531" quat="0.873302 0.121842 -0.00762937 -0.471636" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0449619 0.0189366 0.001" pos="-0.0493068 -0.663237 0.868" quat="0.197605 -0.230279 -0.190651 -0.933582" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114517 0.0448441 0.001" pos="-0.153913 -0.818245 0.631976" quat="0.280223 0.112211 0.205472 -0.930948" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0681818 0.0228358 0.001" pos="-0.157237 -0.683506 0.768928" quat="0.62724 0.412887 -0.270155 -0.602586" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0948278 0.0408405 0.001" pos="0.165084 -0.883347 0.68703" quat="0.607456 0.106046 0.1857 -0.765028" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0619967 0.0267018 0.001" pos="-0.0135028 -0.265875 0.624975" quat="0.879147 -0.0074058 0.156869 0.44993" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0895302 0.0350548 0.001" pos="0.0968387 -0.50772 0.909227" quat="0.722573 0.141223 -0.522844 -0.429626" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0625985 0.0258123 0.001" pos="-0.138538 -0.746246 0.706259" quat="0.206384 0.104712 -0.118557 0.965601" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0517753 0.0199562 0.001" pos="-0.0521696 -0.619785 0.864488" quat="0.295447 0.235904 -0.319629 0.868848" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.082489 0.0294853 0.001" pos="0.0677075 -0.691368 0.837749" quat="0.920798 -0.155578 0.0405103 -0.355366" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0438121 0.0195433 0.001" pos="-0.143435 -0.78962 0.647778" quat="0.0529723 -0.135688 0.0404344 0.988508" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.08061 0.0263559 0.001" pos="-0.348691 -0.7027 0.700249" quat="0.033086 0.235252 -0.126886 -0.963048" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0671917 0.0270594 0.001" pos="0.0850445 -0.335871 0.856546" quat="0.690005 -0.0405499 0.0611918 0.720072" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0785382 0.0324349 0.001" pos="0.425156 -0.681322 0.64228" quat="0.914285 -0.0553413 0.303595 -0.262394" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0553152 0.0187196 0.001" pos="0.355173 -0.668011 0.793078" quat="0.766888 0.293208 -0.285587 0.494321" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0881418 0.0303113 0.001" pos="-0.0621452 -0.723703 0.847821" quat="0.450629 -0.173672 -0.00453714 -0.875643" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0994067 0.0309127 0.001" pos="0.171751 -0.245058 0.644329" quat="0.604872 -0.521191 0.0969574 0.594212" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0453112 0.0162977 0.001" pos="0.43234 -0.615698 0.663939" quat="0.882083 0.242858 0.402532 0.0302944" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0953408 0.0335784 0.001" pos="0.29691 -0.68268 0.841241" quat="0.319221 0.506118 -0.260123 0.757812" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0917926 0.0305289 0.001" pos="0.0530214 -0.558263 0.83472" quat="0.761561 -0.459713 -0.34021 0.30487" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0892813 0.0272369 0.001" pos="-0.0281249 -0.761925 0.776872" quat="0.803476 -0.166338 -0.566501 -0.0763819" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0811219 0.0359362 0.001" pos="0.410907 -0.669085 0.724648" quat="0.975261 -0.162348 -0.0236625 0.148154" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0860249 0.0299961 0.001" pos="0.372569 -0.710577 0.724753" quat="0.936877 0.0565603 0.0161608 0.344674" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0835735 0.0306256 0.001" pos="0.279642 -0.865286 0.744032" quat="0.593053 -0.362764 0.192641 -0.692517" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0451613 0.017137 0.001" pos="0.28601 -0.755996 0.769775" quat="0.587131 0.509921 -0.394023 0.489901" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0944968 0.0301115 0.001" pos="-0.319724 -0.65463 0.829688" quat="0.304351 0.390307 -0.229236 0.838142" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0624301 0.025951 0.001" pos="-0.258104 -0.724503 0.675426" quat="0.617699 0.11808 0.346103 -0.696217" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0760394 0.0248209 0.001" pos="-0.156887 -0.784121 0.614824" quat="-0.00471944 0.236594 -0.0824196 -0.968095" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.12203 0.0497862 0.001" pos="0.410382 -0.650008 0.555695" quat="0.919414 0.219018 0.313761 0.0909062" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0810987 0.0256268 0.001" pos="-0.0461912 -0.869534 0.678428" quat="0.724369 -0.219193 0.350523 -0.551705" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118844 0.05 0.001" pos="0.0770004 -0.749211 0.812804" quat="0.896455 -0.044193 0.0659849 -0.435959" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.105982 0.0471657 0.001" pos="-0.240259 -0.717072 0.770957" quat="0.509731 -0.0262593 0.387917 -0.767467" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0963121 0.0406802 0.001" pos="-0.0565756 -0.17866 0.603838" quat="0.788081 -0.211008 0.159848 0.555744" material="leaf"/>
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
    <body name="avocado" pos="0.00243385 -0.349457 0.589818" quat="0.987981 -0.100344 0.117576 0">
      <geom name="avocado_body" type="ellipsoid" size="0.022051 0.022051 0.0304417" pos="0 0 -0.00893175" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.015627 0.015627 0.0276276" pos="0 0 0.0117459" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0373735 -0.00219027 -0.00161799 0.056302" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00219027 -0.00161799 0.056302 -0.00876109 -0.00647196 0.0752305" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00876109 -0.00647196 0.0752305 -0.0197125 -0.0145619 0.0941589" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00212849 0.01708 0.54732" xyaxes="-0.999486 0.0320569 0 0.00215273 0.0671187 0.997743" fovy="69.4"/>
  </worldbody>
</mujoco>
