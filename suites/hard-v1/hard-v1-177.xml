<mujoco model="hard-v1-177">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.291141" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.291141 0.12124 -0.495621 0.50816" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.12124 -0.495621 0.50816 0.137248 -0.463939 0.681073" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.137248 -0.463939 0.681073 0.200177 -0.469453 0.771975" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.137248 -0.463939 0.681073 0.168456 -0.496264 0.803104" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.12124 -0.495621 0.50816 0.137432 -0.509278 0.671961" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.137432 -0.509278 0.671961 0.204617 -0.486789 0.773266" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.137432 -0.509278 0.671961 0.173262 -0.462935 0.760461" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.137432 -0.509278 0.671961 0.209628 -0.50214 0.778547" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.12124 -0.495621 0.50816 0.231571 -0.428956 0.591573" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.231571 -0.428956 0.591573 0.312662 -0.441484 0.656586" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.231571 -0.428956 0.591573 0.303457 -0.427475 0.668317" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.291141 0.0142987 -0.390062 0.546244" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0142987 -0.390062 0.546244 0.00335387 -0.248772 0.644614" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0142987 -0.390062 0.546244 0.0343621 -0.361848 0.758556" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0343621 -0.361848 0.758556 0.0807427 -0.39131 0.879371" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0343621 -0.361848 0.758556 0.00980977 -0.319896 0.824521" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.291141 -0.0608755 -0.526912 0.423077" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0608755 -0.526912 0.423077 -0.0799936 -0.497241 0.539095" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0799936 -0.497241 0.539095 -0.115106 -0.517417 0.617516" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0799936 -0.497241 0.539095 -0.0781755 -0.449224 0.607283" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0799936 -0.497241 0.539095 -0.104605 -0.444088 0.603391" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0608755 -0.526912 0.423077 -0.0649664 -0.561566 0.532308" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0649664 -0.561566 0.532308 -0.0648943 -0.546337 0.605589" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0649664 -0.561566 0.532308 -0.0549061 -0.570483 0.606722" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0649664 -0.561566 0.532308 -0.0665348 -0.543358 0.600557" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.291141 0.0458985 -0.607333 0.46301" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0458985 -0.607333 0.46301 0.0273563 -0.700047 0.593526" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0273563 -0.700047 0.593526 0.0296589 -0.786968 0.641064" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0273563 -0.700047 0.593526 0.0565888 -0.802475 0.64964" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0458985 -0.607333 0.46301 0.108446 -0.734 0.508763" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.108446 -0.734 0.508763 0.173419 -0.795049 0.501126" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.108446 -0.734 0.508763 0.184725 -0.792964 0.544328" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0458985 -0.607333 0.46301 0.100352 -0.747525 0.520337" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.100352 -0.747525 0.520337 0.122944 -0.822167 0.597895" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.100352 -0.747525 0.520337 0.0991074 -0.846271 0.522821" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.0259328 -0.373702 0.669356 -0.0130481 -0.354791 0.670527" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0610686 0.020254 0.001" pos="0.0680779 -0.459706 0.851336" quat="0.660276 -0.243882 0.218316 -0.67594" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111377 0.0338163 0.001" pos="0.0591783 -0.500224 0.86416" quat="0.0129076 -0.267322 0.0275105 -0.963128" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0579747 0.0181035 0.001" pos="-0.0626879 -0.322728 0.823426" quat="0.0140228 -0.00212957 0.0983644 -0.995049" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0484474 0.0201272 0.001" pos="0.136647 -0.793157 0.451382" quat="0.534268 0.467252 0.210338 -0.672303" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0599985 0.0242502 0.001" pos="0.119885 -0.855746 0.457785" quat="0.779619 -0.169669 0.583865 -0.150026" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.106067 0.0456806 0.001" pos="0.014227 -0.487014 0.862523" quat="0.427133 -0.339893 0.331898 -0.769334" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0411983 0.015 0.001" pos="0.347789 -0.397924 0.651403" quat="0.846019 -0.311085 -0.100375 0.421191" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.077493 0.0258685 0.001" pos="-0.106244 -0.60912 0.6257" quat="0.654258 -0.346199 0.260404 -0.619905" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0519168 0.0194381 0.001" pos="-0.00138321 -0.270051 0.784722" quat="0.600687 -0.1003 0.161985 0.776451" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0793874 0.0316139 0.001" pos="-0.0339206 -0.796357 0.638888" quat="0.3145 -0.120394 -0.0253631 -0.94125" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0859458 0.0331721 0.001" pos="-0.161073 -0.557625 0.634091" quat="0.0553895 -0.143338 0.00822609 -0.988088" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.119336 0.0369912 0.001" pos="0.0718061 -0.164073 0.573676" quat="0.865505 0.0397778 0.281456 0.412434" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104945 0.0436582 0.001" pos="-0.00928834 -0.208317 0.78487" quat="0.646239 0.0525649 0.312245 0.694345" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.049153 0.0155358 0.001" pos="-0.0556133 -0.605681 0.620458" quat="0.669288 -0.352843 0.00484443 -0.653859" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0417707 0.015 0.001" pos="0.136029 -0.859767 0.488154" quat="0.872594 0.24967 0.2502 -0.337112" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.120979 0.0480465 0.001" pos="0.302471 -0.301124 0.696504" quat="0.733386 0.148109 -0.101216 0.655716" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0421737 0.0188214 0.001" pos="-0.133833 -0.552825 0.571633" quat="0.3946 -0.21007 0.598723 -0.664599" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0486743 0.0218445 0.001" pos="0.165244 -0.468607 0.800756" quat="0.21876 0.470282 0.197693 0.831803" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0717867 0.0250947 0.001" pos="-0.00609726 -0.795851 0.719643" quat="-0.0655904 -0.538236 0.194684 -0.817373" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0945908 0.0423041 0.001" pos="0.0720004 -0.229823 0.829938" quat="0.816092 0.343124 0.15418 0.438735" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0695738 0.0212094 0.001" pos="-0.0465232 -0.818906 0.657551" quat="0.220694 0.0319286 -0.566997 -0.792962" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0746942 0.0242895 0.001" pos="0.262588 -0.417692 0.713802" quat="0.410541 0.50846 -0.34556 0.673434" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.117097 0.0440605 0.001" pos="-0.0360857 -0.35996 0.915985" quat="0.0562114 0.357869 0.055082 0.930449" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0799298 0.0257933 0.001" pos="0.0878998 -0.886459 0.437551" quat="0.656213 -0.101754 0.717189 -0.211355" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10184 0.0361055 0.001" pos="0.287357 -0.76671 0.495044" quat="0.961273 0.123105 0.230585 0.0873451" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.124038 0.0495997 0.001" pos="0.0784144 -0.431515 0.88696" quat="0.371258 0.195872 -0.376545 0.825842" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.089785 0.031062 0.001" pos="-0.118325 -0.499481 0.69" quat="0.398535 -0.386765 -0.209294 -0.804847" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106735 0.0408338 0.001" pos="-0.13244 -0.640037 0.626761" quat="0.454242 -0.127893 -0.221345 -0.853413" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.107872 0.0441127 0.001" pos="-0.0448452 -0.789417 0.728348" quat="0.116732 -0.430067 -0.0646032 -0.892884" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0539033 0.0178242 0.001" pos="0.18982 -0.411779 0.805977" quat="0.591383 0.30099 -0.0762736 0.744213" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.108049 0.0385179 0.001" pos="0.0595616 -0.482123 0.847363" quat="-0.0839383 0.271248 0.394118 0.8741" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0457559 0.015 0.001" pos="0.169095 -0.493264 0.818432" quat="0.232549 -0.436038 -0.0141877 -0.869247" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0536474 0.0196688 0.001" pos="0.0916507 -0.811324 0.658025" quat="0.128152 0.505615 -0.0595189 0.85111" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0698644 0.0241178 0.001" pos="0.14219 -0.412404 0.78749" quat="0.530311 0.231357 -0.326856 0.747268" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.120638 0.0415179 0.001" pos="0.271655 -0.707705 0.554773" quat="0.930507 -0.267199 -0.156153 0.1959" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.080606 0.0335913 0.001" pos="-0.075055 -0.599821 0.644829" quat="0.81463 0.214095 -0.294066 -0.451737" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.107052 0.0468285 0.001" pos="0.102526 -0.757024 0.685802" quat="0.499274 0.446448 -0.36439 0.647016" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0432381 0.0176454 0.001" pos="0.142949 -0.874388 0.496764" quat="0.881109 0.3163 0.137797 -0.32344" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.103295 0.0407452 0.001" pos="0.0329739 -0.593215 0.627686" quat="0.950501 -0.123407 -0.17943 -0.221638" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0542663 0.0234019 0.001" pos="-0.0208684 -0.801202 0.686255" quat="0.265026 -0.255008 -0.445441 -0.816281" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114989 0.0412794 0.001" pos="0.297394 -0.57126 0.756239" quat="0.845497 0.416573 -0.130321 -0.307602" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105803 0.0399107 0.001" pos="0.317808 -0.555725 0.67766" quat="0.752671 -0.0141585 -0.152221 -0.640402" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0828927 0.0310256 0.001" pos="0.0619109 -0.881811 0.442412" quat="0.386147 0.40062 0.234465 -0.797132" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101716 0.0443473 0.001" pos="0.0639291 -0.884201 0.568209" quat="0.727117 0.081043 0.408872 -0.545487" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0432372 0.0179616 0.001" pos="-0.0937938 -0.504111 0.56955" quat="0.488353 0.117162 0.141893 0.853024" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0787132 0.0256334 0.001" pos="0.238904 -0.750797 0.504302" quat="0.796659 0.595118 0.0628006 0.0849948" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.117767 0.0453239 0.001" pos="0.21599 -0.344084 0.761196" quat="0.593594 0.552623 0.298077 0.503393" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0746886 0.0305138 0.001" pos="0.14735 -0.522148 0.822863" quat="0.202137 -0.478917 -0.0114679 -0.854194" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110339 0.0381527 0.001" pos="-0.0216029 -0.510879 0.698557" quat="0.84126 -0.135446 -0.39463 -0.343807" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0765718 0.0304083 0.001" pos="0.0863171 -0.312839 0.92624" quat="0.72482 -0.071228 -0.407227 0.551116" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0432421 0.017329 0.001" pos="-0.107387 -0.582532 0.612364" quat="0.296022 -0.218419 0.035553 -0.929193" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0605093 0.0189141 0.001" pos="-0.00484956 -0.273665 0.540942" quat="0.629804 0.0799906 0.550517 0.542106" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.109127 0.0381701 0.001" pos="0.0977331 -0.780815 0.70883" quat="0.347761 0.532827 -0.211298 0.741964" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0958069 0.0316997 0.001" pos="-0.0287597 -0.87083 0.667567" quat="0.334093 -0.0570951 -0.081966 -0.937232" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0686168 0.0273376 0.001" pos="0.108963 -0.426508 0.799583" quat="0.334336 0.061108 -0.561852 0.754193" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106221 0.0439434 0.001" pos="-0.0270934 -0.564431 0.685544" quat="0.91078 0.176234 -0.342748 -0.148138" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0707137 0.0227658 0.001" pos="0.234987 -0.773064 0.449953" quat="0.916342 -0.213002 0.287214 0.180155" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0405226 0.0173969 0.001" pos="0.21492 -0.507797 0.690592" quat="0.915808 -0.364222 0.16041 0.0539101" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0438461 0.0180546 0.001" pos="0.243305 -0.473567 0.732374" quat="0.873959 -0.424329 0.0931469 0.217863" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0802113 0.0359395 0.001" pos="0.124664 -0.770439 0.588069" quat="0.956889 0.188956 0.112141 -0.189958" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.100032 0.0319764 0.001" pos="0.0970077 -0.263224 0.769737" quat="0.879149 0.0946129 0.0241276 0.466437" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.120226 0.0456566 0.001" pos="0.161547 -0.631308 0.804381" quat="0.676264 0.130846 -0.144433 -0.710412" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0672083 0.0239714 0.001" pos="0.113899 -0.87042 0.534415" quat="0.698232 0.0550315 0.277069 -0.657781" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.085268 0.0257574 0.001" pos="0.279028 -0.568723 0.758118" quat="0.901232 -0.240361 0.160025 -0.32311" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0534076 0.0232278 0.001" pos="-0.0969764 -0.483094 0.596589" quat="0.525967 -0.0160045 -0.0204491 0.850109" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.1186 0.0478315 0.001" pos="0.143385 -0.375691 0.780039" quat="0.490974 0.361371 0.202813 0.766304" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0579127 0.0200579 0.001" pos="-0.136285 -0.450537 0.617325" quat="0.449362 0.275953 0.136744 0.838585" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.118005 0.0421873 0.001" pos="-0.0623314 -0.864999 0.588799" quat="0.270662 0.285194 -0.240378 -0.887482" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.103282 0.038051 0.001" pos="0.195238 -0.39207 0.84377" quat="0.791431 0.0415626 -0.261792 0.550794" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.108481 0.047836 0.001" pos="0.14021 -0.614054 0.799854" quat="0.627603 0.0517762 -0.110632 -0.768891" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0868933 0.0311795 0.001" pos="0.275886 -0.466427 0.707209" quat="0.973105 0.0507657 0.18513 0.127347" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.068412 0.0305952 0.001" pos="0.357485 -0.455119 0.615749" quat="0.937 -0.215105 0.248907 -0.117499" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0999699 0.0372422 0.001" pos="0.262598 -0.400819 0.735816" quat="0.546189 0.379275 -0.453476 0.593454" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.040703 0.0169012 0.001" pos="-0.0294779 -0.226751 0.609434" quat="0.311784 -0.313398 -0.15904 0.882768" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.073719 0.0236766 0.001" pos="-0.162682 -0.448627 0.596681" quat="0.153346 0.0690911 -0.298783 0.939383" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.118025 0.038149 0.001" pos="0.281646 -0.308106 0.696626" quat="0.689772 0.21054 -0.10319 0.68501" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10075 0.0376331 0.001" pos="-0.0679272 -0.618107 0.649668" quat="0.836276 -0.0666158 -0.123856 -0.529966" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.059273 0.0256068 0.001" pos="0.146049 -0.397195 0.849282" quat="0.969956 0.220733 0.0552321 -0.0860912" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.107041 0.0416851 0.001" pos="0.0238056 -0.885696 0.443217" quat="0.29707 0.320135 0.134208 -0.889523" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0567595 0.0200905 0.001" pos="0.111877 -0.377096 0.767142" quat="0.842137 -0.529052 0.101702 -0.0237896" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0452321 0.015 0.001" pos="0.0689847 -0.867647 0.477588" quat="0.370937 0.334448 0.266313 -0.824395" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11402 0.0466273 0.001" pos="0.115228 -0.240884 0.686174" quat="0.856691 0.438322 -0.151079 0.226116" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.107496 0.0445933 0.001" pos="-0.0315108 -0.595817 0.641928" quat="0.815347 -0.357571 -0.0571273 -0.451763" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.104342 0.0337192 0.001" pos="0.264842 -0.542625 0.661926" quat="0.648361 -0.316946 0.0300634 -0.69157" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.110112 0.0343899 0.001" pos="0.0764091 -0.760613 0.736766" quat="0.717037 -0.420095 -0.455372 -0.319396" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.117266 0.05 0.001" pos="0.0700048 -0.795547 0.715429" quat="-0.0202279 0.548327 0.206191 0.810193" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0470657 0.0179554 0.001" pos="0.245131 -0.454167 0.743142" quat="0.923211 0.17015 0.221817 0.263681" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.118962 0.0362035 0.001" pos="-0.155125 -0.626436 0.655657" quat="0.409111 -0.0422515 -0.440428 -0.798039" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103046 0.0415912 0.001" pos="0.0961467 -0.504368 0.862744" quat="0.729007 -0.234204 0.216002 -0.605839" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120368 0.0362086 0.001" pos="-0.0357693 -0.415464 0.930416" quat="0.146534 -0.294619 -0.0818075 -0.940763" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0431744 0.0168024 0.001" pos="0.206421 -0.415516 0.752666" quat="0.795988 0.27614 0.10813 0.527692" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0613655 0.0184794 0.001" pos="0.0372737 -0.859568 0.496842" quat="0.251171 0.173639 0.0037509 -0.952233" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0853435 0.0366077 0.001" pos="-0.168856 -0.589859 0.580662" quat="0.428332 0.102075 0.0151822 -0.89771" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.069883 0.0252575 0.001" pos="0.0861246 -0.321991 0.566827" quat="0.946547 -0.197841 -0.0655662 0.246189" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0497128 0.0190002 0.001" pos="-0.0837095 -0.606949 0.606238" quat="0.584404 0.115381 -0.506322 -0.623536" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0855034 0.0313629 0.001" pos="0.270199 -0.377174 0.746223" quat="0.251885 0.537622 0.0916002 0.799453" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0438072 0.0195563 0.001" pos="0.178773 -0.812368 0.447107" quat="0.754853 0.0675467 0.587567 -0.283548" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0709112 0.0303527 0.001" pos="0.171125 -0.411704 0.756725" quat="0.636869 0.197244 0.0513324 0.743544" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.043652 0.015 0.001" pos="0.288556 -0.462909 0.587305" quat="0.928671 0.115888 0.124415 -0.329637" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100372 0.0405855 0.001" pos="0.0263664 -0.862683 0.646287" quat="0.163195 -0.234128 0.0845316 -0.954676" material="leaf"/>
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
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.029845 -0.363258 0.559964" quat="0.995597 -0.0351183 0.0869144 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182704 0.0182704 0.02584" pos="0 0 -0.000201787" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180886 0.0180886 0.0257765" pos="0 0 0.000265364" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0240418 -0.00029367 6.80096e-05 0.0534009" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00029367 6.80096e-05 0.0534009 -0.00117468 0.000272038 0.08276" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00117468 0.000272038 0.08276 -0.00264303 0.000612086 0.112119" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0076192 -0.0277578 0.578812" xyaxes="-0.993823 0.110977 0 -0.00618658 -0.0554022 0.998445" fovy="69.4"/>
  </worldbody>
</mujoco>
