<mujoco model="hard-v2-209">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.317855" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.317855 0.0644728 -0.544725 0.486344" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0644728 -0.544725 0.486344 0.0415671 -0.516763 0.605444" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0415671 -0.516763 0.605444 0.0465618 -0.453782 0.675343" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0415671 -0.516763 0.605444 0.0374964 -0.520635 0.701554" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0415671 -0.516763 0.605444 0.0224941 -0.458998 0.663788" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0644728 -0.544725 0.486344 0.0643552 -0.535773 0.615519" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0643552 -0.535773 0.615519 0.0487136 -0.482558 0.677906" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0643552 -0.535773 0.615519 0.092168 -0.546889 0.687473" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0643552 -0.535773 0.615519 0.040367 -0.504529 0.695614" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0644728 -0.544725 0.486344 0.141701 -0.603202 0.573906" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.141701 -0.603202 0.573906 0.162404 -0.634483 0.664045" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.141701 -0.603202 0.573906 0.185413 -0.653103 0.621329" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.141701 -0.603202 0.573906 0.210945 -0.624553 0.611008" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.317855 0.0101501 -0.407399 0.521792" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0101501 -0.407399 0.521792 -0.0524182 -0.32206 0.594886" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0101501 -0.407399 0.521792 0.01273 -0.319794 0.582492" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.317855 -0.127362 -0.584448 0.54626" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.127362 -0.584448 0.54626 -0.293135 -0.596637 0.651103" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.293135 -0.596637 0.651103 -0.43288 -0.642858 0.702922" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.293135 -0.596637 0.651103 -0.422309 -0.647285 0.684758" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.127362 -0.584448 0.54626 -0.198184 -0.544155 0.711105" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.198184 -0.544155 0.711105 -0.199338 -0.534996 0.848716" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.198184 -0.544155 0.711105 -0.277018 -0.550935 0.824734" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.127362 -0.584448 0.54626 -0.266884 -0.519968 0.684047" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.266884 -0.519968 0.684047 -0.313602 -0.508388 0.826907" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.266884 -0.519968 0.684047 -0.379158 -0.521391 0.758357" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.266884 -0.519968 0.684047 -0.394934 -0.45805 0.725811" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.317855 0.0243751 -0.598133 0.463616" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0243751 -0.598133 0.463616 -0.0165618 -0.605643 0.579822" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0165618 -0.605643 0.579822 -0.018538 -0.614522 0.662026" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0165618 -0.605643 0.579822 -0.0641896 -0.631566 0.661881" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0165618 -0.605643 0.579822 -0.00984731 -0.607831 0.653858" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0243751 -0.598133 0.463616 -0.0254373 -0.604319 0.564226" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0254373 -0.604319 0.564226 -0.0216887 -0.588904 0.643138" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0254373 -0.604319 0.564226 -0.079596 -0.594065 0.617714" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0243751 -0.598133 0.463616 -0.0232336 -0.609546 0.574606" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0232336 -0.609546 0.574606 -0.0560206 -0.571313 0.649918" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0232336 -0.609546 0.574606 -0.020823 -0.607214 0.666319" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0232336 -0.609546 0.574606 -0.0538097 -0.633628 0.637995" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.198249 -0.543637 0.71889 -0.0335933 -0.411008 0.711444" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.117183 0.0466903 0.001" pos="-0.204395 -0.538639 0.934493" quat="0.734592 0.484851 -0.364571 0.303943" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119132 0.0495384 0.001" pos="-0.0727613 -0.464328 0.645655" quat="0.212085 -0.00362235 0.338141 0.916879" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0441269 0.0167863 0.001" pos="-0.23566 -0.490825 0.843047" quat="0.422934 0.113168 0.0238876 0.898749" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0897615 0.0337108 0.001" pos="-0.249741 -0.634899 0.881133" quat="0.779621 -0.149593 -0.237882 -0.559666" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0798838 0.0274469 0.001" pos="-0.102196 -0.36366 0.658238" quat="0.306174 -0.342715 -0.231744 -0.857379" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0811814 0.0343278 0.001" pos="-0.0268552 -0.466471 0.73308" quat="0.00576164 -0.346161 0.119712 -0.930488" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0481541 0.0181857 0.001" pos="-0.459733 -0.625237 0.730603" quat="0.218396 0.394977 -0.0506663 0.890915" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0751384 0.0282559 0.001" pos="-0.0959789 -0.586432 0.642059" quat="0.134863 0.159678 -0.120117 0.970509" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0710424 0.0314543 0.001" pos="-0.410014 -0.71276 0.720189" quat="0.623456 -0.242183 0.0174095 -0.7432" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.108374 0.0335214 0.001" pos="0.301263 -0.616834 0.528504" quat="0.844424 0.40226 0.331301 -0.123996" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.048835 0.0180524 0.001" pos="-0.0171151 -0.617557 0.687696" quat="0.857452 -0.228456 -0.460436 0.0241282" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.103242 0.0386459 0.001" pos="0.116861 -0.299505 0.634706" quat="0.969456 -0.0220149 -0.229639 0.0832824" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0456398 0.0196218 0.001" pos="-0.381153 -0.572871 0.652896" quat="0.353347 -0.0534941 0.19066 0.914294" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0692627 0.0283719 0.001" pos="-0.139284 -0.580422 0.564206" quat="0.0996287 -0.259128 0.00671679 0.960667" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0747516 0.029219 0.001" pos="-0.0295974 -0.465278 0.688949" quat="0.332968 0.0860769 -0.111635 0.932341" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100268 0.03502 0.001" pos="0.0989979 -0.515377 0.77448" quat="0.834875 -0.133482 -0.480069 -0.233882" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0523199 0.018336 0.001" pos="-0.323796 -0.572157 0.837795" quat="0.623781 0.118224 -0.362907 -0.68207" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.114939 0.0419317 0.001" pos="-0.402657 -0.413197 0.826372" quat="0.558017 0.31336 -0.0380449 0.767447" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0645248 0.027214 0.001" pos="-0.432348 -0.72617 0.683947" quat="0.660966 0.00239156 0.00500185 -0.750395" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104499 0.0426883 0.001" pos="-0.394268 -0.594038 0.829904" quat="0.387126 0.0414347 -0.214393 -0.895797" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0485266 0.0189822 0.001" pos="-0.409532 -0.512752 0.706556" quat="-0.00136155 -0.336634 -0.20015 0.920117" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0579805 0.0259829 0.001" pos="0.166102 -0.660747 0.691291" quat="-0.131737 -0.591893 0.256043 -0.752828" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.122103 0.0371111 0.001" pos="-0.170416 -0.706185 0.617779" quat="0.211513 0.260508 -0.32747 -0.883267" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0676039 0.0300721 0.001" pos="-0.1483 -0.629895 0.589089" quat="0.255903 0.136569 0.174961 -0.940878" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0817108 0.0292701 0.001" pos="0.0721287 -0.567169 0.760799" quat="0.76716 -0.267652 -0.278124 -0.512323" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0583236 0.0247795 0.001" pos="-0.264487 -0.486934 0.850395" quat="0.554703 0.475463 0.125513 0.671183" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0878708 0.0361826 0.001" pos="-0.0971222 -0.685187 0.650946" quat="0.452939 -0.401055 0.215633 -0.766488" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0909903 0.0358608 0.001" pos="0.057973 -0.530785 0.646074" quat="0.871263 0.270884 0.0106549 0.409157" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0570247 0.0195976 0.001" pos="-0.388211 -0.577202 0.718409" quat="0.465002 0.0010686 0.279999 -0.839865" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.104349 0.0429671 0.001" pos="-0.45897 -0.607537 0.588001" quat="0.0989557 -0.392574 -0.0114305 0.91431" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0514841 0.0220573 0.001" pos="-0.0242629 -0.626816 0.714829" quat="0.894547 -0.00764061 -0.445447 0.0361217" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0822765 0.0264912 0.001" pos="-0.479576 -0.621394 0.614979" quat="0.0769271 -0.389795 -0.113629 0.910621" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0611199 0.0245685 0.001" pos="-0.320175 -0.488321 0.824264" quat="0.463859 0.0196528 0.0411186 0.884736" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0688263 0.0224062 0.001" pos="0.190874 -0.667819 0.668923" quat="0.523042 -0.467541 -0.152897 -0.696028" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.114498 0.0444736 0.001" pos="-0.456121 -0.599397 0.695332" quat="0.307009 0.270243 -0.0838662 -0.90867" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0457568 0.0158438 0.001" pos="0.101452 -0.45863 0.688554" quat="0.774796 -0.568639 -0.251062 0.115359" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0841509 0.035386 0.001" pos="0.00351384 -0.704033 0.673799" quat="0.715869 0.234329 -0.327231 -0.570563" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102365 0.0449485 0.001" pos="0.237707 -0.521816 0.614296" quat="0.896543 0.0335236 -0.113754 0.426787" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0982138 0.0372163 0.001" pos="-0.435631 -0.759243 0.695017" quat="0.645012 0.158496 -0.243883 -0.706654" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0980645 0.0425734 0.001" pos="0.16368 -0.627375 0.718813" quat="-0.0369896 0.680447 0.105105 0.724277" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0609209 0.0198899 0.001" pos="-0.412151 -0.697944 0.731979" quat="0.567458 -0.359122 0.0103966 -0.740888" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0967464 0.0382212 0.001" pos="-0.157208 -0.611813 0.612493" quat="0.0613374 -0.0702739 -0.22041 0.970937" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.118207 0.0373306 0.001" pos="0.116617 -0.571889 0.675284" quat="0.974274 -0.159626 -0.102482 0.121683" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0853304 0.0269504 0.001" pos="-0.11919 -0.703948 0.608897" quat="0.40113 0.115203 0.102175 -0.902986" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0463829 0.019009 0.001" pos="-0.0873034 -0.586926 0.655203" quat="0.374445 0.263136 0.14411 0.877373" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0485996 0.0201181 0.001" pos="-0.00120892 -0.556729 0.669806" quat="0.732858 -0.585003 -0.345411 -0.037171" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0972955 0.043061 0.001" pos="0.177078 -0.745941 0.565745" quat="0.665307 0.23725 0.0617676 -0.705169" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0960876 0.038899 0.001" pos="0.001063 -0.540087 0.744159" quat="-0.186054 0.281394 0.570184 0.749061" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0905486 0.0313652 0.001" pos="-0.362586 -0.396137 0.654324" quat="0.498054 -0.385114 -0.0853949 0.772229" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107734 0.0328291 0.001" pos="-0.389381 -0.340654 0.719617" quat="0.69191 -0.00935445 0.00606294 0.721897" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102291 0.0310451 0.001" pos="-0.116297 -0.456046 0.864777" quat="0.839735 0.385446 0.053785 0.37866" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0491672 0.0160505 0.001" pos="-0.0202348 -0.602372 0.640262" quat="0.781391 -0.22527 -0.556494 -0.170281" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0864404 0.0319231 0.001" pos="0.0646616 -0.648365 0.663551" quat="0.156626 -0.202944 -0.0540897 -0.965068" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.041221 0.0159669 0.001" pos="0.198659 -0.674165 0.612022" quat="0.571696 -0.468513 0.322836 -0.591131" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0929117 0.0384315 0.001" pos="0.0667149 -0.647758 0.684034" quat="0.650868 -0.0460597 -0.0959715 -0.75169" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0747497 0.0229644 0.001" pos="-0.208609 -0.451511 0.798504" quat="0.658185 -0.109891 -0.248256 0.702201" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10432 0.0376487 0.001" pos="-0.0550958 -0.69075 0.693657" quat="0.160578 -0.578672 0.580355 -0.550038" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0431952 0.0170961 0.001" pos="-0.422252 -0.466416 0.77651" quat="-0.163859 -0.488302 0.401352 -0.757382" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.111717 0.0477153 0.001" pos="-0.0104066 -0.55501 0.756974" quat="-0.0044984 -0.329666 0.126267 -0.935605" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107966 0.0466082 0.001" pos="0.0196653 -0.331349 0.704717" quat="0.420625 -0.592685 -0.343049 -0.595077" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0537611 0.0215834 0.001" pos="0.0420683 -0.643248 0.677184" quat="0.921405 -0.302845 -0.0407189 -0.240084" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0816182 0.0324794 0.001" pos="0.228389 -0.565646 0.618491" quat="0.932493 0.235658 -0.070717 0.264428" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0606548 0.0231511 0.001" pos="-0.37605 -0.696522 0.650921" quat="0.640998 0.0805012 0.0959142 -0.75726" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119345 0.0472036 0.001" pos="-0.051276 -0.203767 0.531213" quat="0.680935 -0.201443 0.14413 0.689185" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0449051 0.0193529 0.001" pos="-0.0403267 -0.662253 0.657523" quat="0.426928 -0.40064 0.358187 -0.72727" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0664943 0.0291919 0.001" pos="-0.451466 -0.480736 0.674525" quat="0.209263 0.283791 0.227906 -0.907596" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.100404 0.0348024 0.001" pos="-0.458024 -0.685223 0.587913" quat="0.21534 0.474147 -0.0203079 -0.853464" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0594636 0.0184975 0.001" pos="0.189264 -0.682121 0.636264" quat="0.710022 -0.0249402 -0.330473 -0.621316" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0852135 0.0367337 0.001" pos="0.101608 -0.303794 0.62348" quat="0.969175 -0.0667776 -0.223986 0.0779182" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0674062 0.0203232 0.001" pos="0.0152144 -0.678659 0.657871" quat="0.841699 0.121996 -0.220046 -0.477744" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0788468 0.0323763 0.001" pos="-0.0112364 -0.259936 0.54654" quat="0.76665 -0.187857 0.0389981 0.612729" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0520164 0.0207505 0.001" pos="-0.100481 -0.617651 0.636178" quat="0.227685 -0.149173 0.125067 -0.954078" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.123281 0.0478424 0.001" pos="-0.205228 -0.544956 0.902134" quat="0.845249 -0.414392 -0.214885 -0.260113" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.112947 0.0377206 0.001" pos="-0.372919 -0.347466 0.756185" quat="0.658094 0.244488 0.0376507 0.71114" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.101747 0.0308261 0.001" pos="-0.10264 -0.483484 0.608596" quat="0.550148 -0.245558 -0.323529 0.729635" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0461824 0.0184182 0.001" pos="-0.400759 -0.512611 0.732758" quat="0.33741 -0.10623 -0.196717 -0.914424" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.106191 0.0396339 0.001" pos="-0.169431 -0.611955 0.663093" quat="0.169536 -0.0579488 0.0156351 -0.983694" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.110445 0.0427302 0.001" pos="-0.412915 -0.392072 0.830448" quat="0.500561 0.418506 -0.231626 0.721555" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0498059 0.01992 0.001" pos="0.0367788 -0.583447 0.69786" quat="0.681619 -0.156266 0.0171995 -0.714619" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0828144 0.0304936 0.001" pos="0.0162447 -0.529297 0.690717" quat="0.819147 0.0776737 -0.166354 0.543408" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0592556 0.0223677 0.001" pos="0.0283036 -0.300664 0.511811" quat="0.706232 -0.337124 0.131896 0.60843" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0864424 0.0368516 0.001" pos="-0.178377 -0.506993 0.831867" quat="0.76867 0.381789 -0.310943 0.408287" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0697511 0.0308839 0.001" pos="-0.372406 -0.599333 0.746911" quat="0.542902 -0.174886 0.12441 -0.811908" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.113509 0.0360621 0.001" pos="0.0582338 -0.377526 0.68751" quat="0.749217 -0.090499 -0.0370379 0.655067" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0652322 0.0220204 0.001" pos="0.0875027 -0.296157 0.599448" quat="0.980813 -0.0631069 -0.116915 0.142665" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0460382 0.015451 0.001" pos="-0.412424 -0.414131 0.6872" quat="0.545656 -0.242869 0.238853 0.765652" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.105451 0.0410492 0.001" pos="-0.042273 -0.239089 0.516304" quat="0.68697 -0.0793565 0.28976 0.661675" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.119074 0.0374931 0.001" pos="0.107106 -0.581026 0.678482" quat="0.983263 -0.108849 -0.116663 0.0879561" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0831639 0.0296691 0.001" pos="-0.379349 -0.557843 0.759467" quat="0.22815 0.0315079 -0.12969 -0.964435" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.10929 0.0456809 0.001" pos="0.188687 -0.733419 0.634804" quat="0.703112 -0.178953 -0.0497936 -0.686389" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0588334 0.0250323 0.001" pos="0.246126 -0.593156 0.559849" quat="0.896413 0.294454 0.321654 0.0792484" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.119024 0.0479095 0.001" pos="-0.0388211 -0.478179 0.674808" quat="0.659396 -0.0105668 -0.178567 0.730205" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0905543 0.0407036 0.001" pos="-0.0596092 -0.522973 0.686892" quat="0.548776 -0.0555087 -0.38165 0.741692" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.07576 0.0238471 0.001" pos="-0.492771 -0.577871 0.718808" quat="0.392316 0.0745854 -0.0591508 0.914892" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0609929 0.0203247 0.001" pos="-0.427756 -0.463594 0.794125" quat="0.107208 -0.522064 -0.102611 -0.839897" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.113856 0.0395121 0.001" pos="-0.455942 -0.657131 0.584008" quat="0.316541 0.326263 0.397103 -0.797285" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0650093 0.0203143 0.001" pos="-0.0575263 -0.57385 0.71689" quat="0.396932 0.619746 0.160765 0.657658" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0723627 0.0223415 0.001" pos="-0.116882 -0.565334 0.682562" quat="0.318188 0.30814 0.395237 0.804732" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0928028 0.0349502 0.001" pos="-0.414809 -0.492001 0.803031" quat="0.0920859 -0.0109101 0.362219 0.927469" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0583546 0.0180872 0.001" pos="-0.409804 -0.460452 0.740767" quat="0.432193 -0.214097 -0.230761 0.845057" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0708253 0.0288517 0.001" pos="-0.375271 -0.527919 0.751866" quat="0.08004 0.0323419 -0.0323294 -0.995742" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.123193 0.0441404 0.001" pos="0.215838 -0.752175 0.663791" quat="0.642752 -0.323378 0.0513247 -0.692577" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124566 0.0440772 0.001" pos="0.168437 -0.555706 0.694964" quat="0.974016 -0.116517 -0.122923 -0.150351" material="leaf"/>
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
    <geom name="spare_169" type="sphere" size="0.001" pos="219 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_170" type="sphere" size="0.001" pos="220 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_171" type="sphere" size="0.001" pos="221 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0192791 -0.373753 0.601412" quat="0.988631 0.144411 -0.0418744 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186811 0.0186811 0.0240301" pos="0 0 -0.000886769" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0178273 0.0178273 0.0237507" pos="0 0 0.00116616" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0229169 -0.000522582 -0.000456568 0.0542376" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000522582 -0.000456568 0.0542376 -0.00209033 -0.00182627 0.0855584" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00209033 -0.00182627 0.0855584 -0.00470324 -0.00410911 0.116879" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00862843 -0.0825606 0.582778" xyaxes="-0.999402 0.0345803 0 0.0038465 0.111167 0.993794" fovy="69.4"/>
  </worldbody>
</mujoco>
