<mujoco model="hard-v2-112">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.297585" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.297585 -0.0893219 -0.542136 0.497491" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0893219 -0.542136 0.497491 -0.187587 -0.625382 0.600968" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.187587 -0.625382 0.600968 -0.288314 -0.639092 0.654517" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.187587 -0.625382 0.600968 -0.279743 -0.645721 0.651964" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.187587 -0.625382 0.600968 -0.25275 -0.728338 0.651194" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0893219 -0.542136 0.497491 -0.210518 -0.502069 0.577968" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.210518 -0.502069 0.577968 -0.242668 -0.447311 0.648995" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.210518 -0.502069 0.577968 -0.30839 -0.500523 0.636577" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.297585 0.0305877 -0.591288 0.464917" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0305877 -0.591288 0.464917 0.0977756 -0.658763 0.549712" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.0977756 -0.658763 0.549712 0.167081 -0.651976 0.615151" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.0977756 -0.658763 0.549712 0.166086 -0.673551 0.610027" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0305877 -0.591288 0.464917 0.0440949 -0.539589 0.568288" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0440949 -0.539589 0.568288 0.0287294 -0.524533 0.64257" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0440949 -0.539589 0.568288 0.0169293 -0.508673 0.642414" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.297585 0.0446818 -0.497964 0.465657" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0446818 -0.497964 0.465657 0.113179 -0.513843 0.558499" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.113179 -0.513843 0.558499 0.183793 -0.487255 0.604143" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.113179 -0.513843 0.558499 0.146501 -0.548146 0.623454" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0446818 -0.497964 0.465657 0.0743435 -0.403336 0.540291" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0743435 -0.403336 0.540291 0.0560024 -0.346752 0.588755" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0743435 -0.403336 0.540291 0.069958 -0.323632 0.582987" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0446818 -0.497964 0.465657 0.101075 -0.420654 0.550661" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.101075 -0.420654 0.550661 0.129611 -0.378846 0.633832" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.101075 -0.420654 0.550661 0.169625 -0.356 0.58411" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.101075 -0.420654 0.550661 0.161852 -0.387855 0.590492" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.0169293 -0.508673 0.642414 0.00231266 -0.369562 0.63911" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0403386 0.015895 0.001" pos="0.164144 -0.690835 0.654108" quat="0.612977 -0.31875 -0.222491 -0.687863" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0889176 0.0298182 0.001" pos="-0.198362 -0.775192 0.713394" quat="0.840328 -0.0840816 -0.361022 -0.395529" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0628126 0.026162 0.001" pos="-0.0392885 -0.486836 0.639862" quat="0.25067 -0.0101215 0.030351 0.967544" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0400159 0.015 0.001" pos="0.17185 -0.522186 0.634988" quat="0.600469 -0.507467 -0.224068 -0.575941" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0848168 0.0356532 0.001" pos="0.180891 -0.565187 0.645842" quat="0.829986 0.00559492 -0.412638 -0.375262" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0782013 0.0265041 0.001" pos="0.155809 -0.63485 0.694188" quat="0.556875 0.36709 -0.393863 0.632461" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0748019 0.0298704 0.001" pos="-0.351414 -0.625449 0.593581" quat="-0.0161862 -0.363073 -0.243104 0.899342" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.103394 0.0449242 0.001" pos="0.20762 -0.590498 0.524222" quat="0.928247 0.0141177 0.224285 0.296403" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0686791 0.027722 0.001" pos="0.158685 -0.280734 0.551102" quat="0.653985 -0.123883 0.157104 0.729572" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.119171 0.043159 0.001" pos="-0.385419 -0.643046 0.562013" quat="-0.192068 0.318186 -0.513262 -0.773582" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.111267 0.0421475 0.001" pos="0.117874 -0.266442 0.531424" quat="0.592624 -0.257577 -0.0787396 0.759112" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.113338 0.0443147 0.001" pos="-0.196542 -0.790572 0.739809" quat="0.780235 -0.291911 -0.291214 -0.470336" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0682104 0.0259114 0.001" pos="0.16782 -0.450623 0.634307" quat="0.864918 -0.247619 -0.155426 -0.407975" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119384 0.05 0.001" pos="0.0339033 -0.380254 0.619326" quat="0.691734 0.262128 0.291159 0.606646" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0693221 0.0271553 0.001" pos="-0.315346 -0.660764 0.581887" quat="-0.129069 0.370874 -0.571443 -0.720587" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0562423 0.0212507 0.001" pos="-0.199319 -0.762466 0.637292" quat="0.866998 0.0484883 -0.0226998 -0.495426" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0764967 0.028788 0.001" pos="-0.337822 -0.416251 0.653184" quat="0.55394 -0.154742 -0.375843 0.7266" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.04066 0.0182343 0.001" pos="0.0778509 -0.524956 0.668741" quat="0.90147 -0.358629 -0.223715 -0.0932138" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.120433 0.0452737 0.001" pos="-0.262652 -0.525574 0.750793" quat="0.321419 -0.550496 0.0136116 -0.770362" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0592831 0.0194079 0.001" pos="0.169255 -0.432266 0.559943" quat="0.795277 -0.0624134 0.137658 0.587102" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.118929 0.0492869 0.001" pos="0.267666 -0.426773 0.519029" quat="0.737736 -0.518524 0.144307 0.407497" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0822864 0.0335883 0.001" pos="0.160744 -0.73995 0.634768" quat="0.768121 -0.0501725 -0.246574 -0.58879" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.108027 0.0420295 0.001" pos="0.277357 -0.381892 0.536255" quat="0.947947 -0.239005 0.206344 -0.0411819" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0793223 0.0246663 0.001" pos="0.238035 -0.557625 0.602757" quat="0.992571 0.00456876 0.110303 -0.0511319" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0761078 0.0252936 0.001" pos="0.175396 -0.323283 0.582289" quat="0.876404 0.173865 0.241435 0.378677" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.121041 0.0455939 0.001" pos="-0.209171 -0.842897 0.595274" quat="0.760916 0.272909 0.0530535 -0.58627" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.117751 0.05 0.001" pos="-0.365726 -0.683856 0.656519" quat="0.0503319 0.0815385 0.185749 0.977914" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0555816 0.0211934 0.001" pos="0.164088 -0.3324 0.521787" quat="0.568945 -0.549024 0.0458651 0.61055" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.091445 0.0409911 0.001" pos="-0.344219 -0.561239 0.657987" quat="0.354493 0.267349 0.487278 0.751944" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0898284 0.0309341 0.001" pos="-0.34489 -0.708923 0.60178" quat="0.461582 0.0955314 0.370093 -0.800529" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0816101 0.0275364 0.001" pos="0.091361 -0.294915 0.617302" quat="0.569361 0.0285522 0.0738174 0.818269" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.053091 0.0183263 0.001" pos="-0.262237 -0.703358 0.663117" quat="0.669621 -0.0042649 -0.266762 -0.693129" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117189 0.0398184 0.001" pos="-0.198437 -0.836131 0.606485" quat="0.808855 -0.180259 0.296983 -0.474406" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.12468 0.0437237 0.001" pos="0.267971 -0.703948 0.524815" quat="0.935003 -0.172087 0.302126 -0.0698268" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0811354 0.0274448 0.001" pos="-0.0763086 -0.490042 0.628215" quat="0.109524 -0.0554458 0.180193 0.975941" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0612573 0.0271934 0.001" pos="-0.255873 -0.719618 0.571472" quat="0.32713 0.417871 0.0508971 -0.846038" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119719 0.0403175 0.001" pos="-0.0737542 -0.317816 0.572278" quat="0.124192 -0.0299925 0.213966 0.96845" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0948666 0.0339098 0.001" pos="0.0229516 -0.262062 0.527064" quat="0.518897 -0.28343 0.104241 0.799717" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0722814 0.0280573 0.001" pos="-0.0571269 -0.5246 0.639605" quat="0.000512864 0.0214761 0.310701 0.950265" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0982633 0.0439077 0.001" pos="0.1138 -0.716883 0.674577" quat="0.559411 -0.33462 -0.331118 -0.682238" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0489755 0.0215732 0.001" pos="-0.282711 -0.69313 0.675199" quat="0.493762 -0.422078 0.174096 -0.740095" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107852 0.0450634 0.001" pos="-0.355184 -0.709595 0.716375" quat="-0.0233609 0.28732 0.338333 0.895786" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0882953 0.0345943 0.001" pos="-0.290162 -0.582102 0.675147" quat="0.558141 -0.307415 -0.109833 -0.762831" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0423386 0.0167964 0.001" pos="0.0795892 -0.551524 0.640927" quat="0.887856 -0.313227 -0.198767 -0.272198" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0906526 0.0379638 0.001" pos="-0.023773 -0.612067 0.644385" quat="0.395549 -0.25398 0.161812 -0.867671" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0826075 0.0300402 0.001" pos="-0.305498 -0.59762 0.741189" quat="0.351101 0.53731 -0.101305 0.760108" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0917413 0.0393875 0.001" pos="0.260298 -0.555853 0.58609" quat="0.829142 0.445268 -0.0937552 -0.324761" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.083997 0.0368956 0.001" pos="0.00126563 -0.277723 0.535282" quat="0.373171 -0.103459 0.325709 0.862527" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0657099 0.0242934 0.001" pos="0.0691171 -0.416528 0.661722" quat="0.248116 -0.363313 -0.22644 -0.869003" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101334 0.0417205 0.001" pos="0.247194 -0.652168 0.536127" quat="0.953434 0.137432 0.265454 0.0401182" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0790862 0.0288473 0.001" pos="0.128871 -0.339209 0.636511" quat="0.872462 -0.315377 -0.373258 0.00506142" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0862311 0.0309493 0.001" pos="-0.223397 -0.766208 0.735411" quat="0.62533 -0.483219 -0.262558 -0.553648" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0921621 0.0381043 0.001" pos="-0.0722177 -0.505124 0.624794" quat="0.107465 -0.0121387 -0.118049 0.987101" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0628582 0.0237922 0.001" pos="-0.0559575 -0.485294 0.628171" quat="0.110448 -0.140452 -0.344087 0.92178" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.098614 0.036096 0.001" pos="0.158443 -0.385527 0.60282" quat="0.71524 0.0261424 -0.0783907 0.693976" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0835373 0.0369455 0.001" pos="0.10678 -0.304255 0.573093" quat="0.598447 -0.321124 -0.233858 0.695738" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0934079 0.0344923 0.001" pos="0.200315 -0.732046 0.554396" quat="0.870284 0.289042 -0.0139965 -0.398578" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0958806 0.0327695 0.001" pos="0.2469 -0.667174 0.539989" quat="0.923078 0.271551 0.265382 -0.0613173" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.04615 0.015 0.001" pos="0.0138339 -0.462163 0.601912" quat="0.538779 -0.314406 -0.250641 0.740301" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0805355 0.0275266 0.001" pos="-0.16288 -0.728129 0.668101" quat="0.825349 -0.261686 -0.163351 -0.472901" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0934197 0.0376147 0.001" pos="0.106947 -0.281146 0.602546" quat="0.599014 -0.251137 -0.195661 0.734731" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0595751 0.0223635 0.001" pos="0.0433151 -0.346292 0.636604" quat="0.00146056 0.557592 0.0662171 0.827469" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0923652 0.0320173 0.001" pos="0.0661908 -0.293397 0.648102" quat="0.426057 -0.152071 -0.434044 0.779074" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0402819 0.0177324 0.001" pos="-0.259447 -0.514906 0.619413" quat="0.171461 -0.300964 0.220066 -0.911917" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0848879 0.0360878 0.001" pos="0.171352 -0.744284 0.584935" quat="0.841575 -0.147273 0.036446 -0.518396" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0918562 0.0371688 0.001" pos="-0.224681 -0.362644 0.593666" quat="0.723011 -0.130602 0.101364 0.670763" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0999216 0.0401681 0.001" pos="0.168904 -0.548192 0.664236" quat="0.703211 -0.119551 -0.402406 0.573821" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0681381 0.0297367 0.001" pos="0.210724 -0.461138 0.53419" quat="0.834854 -0.347859 0.234673 0.356289" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0708327 0.0242773 0.001" pos="-0.327617 -0.6687 0.588358" quat="0.0895959 0.392185 -0.169125 -0.899756" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0750041 0.0255906 0.001" pos="-0.328238 -0.714537 0.698223" quat="0.0178837 0.283405 0.211516 0.935213" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0885753 0.0280665 0.001" pos="0.216607 -0.459659 0.629282" quat="0.898321 -0.0917692 -0.207266 -0.376348" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0901924 0.0323777 0.001" pos="-0.349535 -0.721296 0.620661" quat="0.0561942 0.115103 0.408671 -0.903649" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0838735 0.0286292 0.001" pos="0.239245 -0.680298 0.559123" quat="0.940963 -0.193476 0.261981 -0.0923157" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.083553 0.0268931 0.001" pos="-0.363904 -0.558667 0.585286" quat="0.383157 0.14287 0.274748 -0.870225" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.112801 0.0353292 0.001" pos="0.114703 -0.318322 0.697122" quat="0.780469 0.252906 -0.518726 0.240479" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0692367 0.0311519 0.001" pos="-0.00128427 -0.575773 0.686417" quat="0.613759 0.0438575 -0.526457 -0.586702" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110088 0.0372694 0.001" pos="-0.309173 -0.654096 0.705013" quat="0.1756 0.312093 -0.288958 0.887843" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0538846 0.0210912 0.001" pos="-0.265271 -0.658252 0.705178" quat="0.491926 -0.480565 -0.321752 -0.650801" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0830578 0.0335663 0.001" pos="0.0591855 -0.335272 0.670401" quat="0.401093 0.528304 -0.411705 0.624915" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0913193 0.0310266 0.001" pos="0.20948 -0.612373 0.572224" quat="0.907231 0.0476745 0.183158 -0.37565" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.117335 0.046074 0.001" pos="0.162486 -0.28977 0.641772" quat="0.945751 -0.0827408 -0.233123 0.210626" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.060113 0.0194813 0.001" pos="0.11704 -0.616967 0.629595" quat="0.551052 0.0150878 -0.0968667 -0.828692" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0932591 0.0287772 0.001" pos="-0.326497 -0.401028 0.642135" quat="0.543204 0.170347 0.106654 0.815191" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0666877 0.0279056 0.001" pos="0.0235576 -0.566522 0.699706" quat="0.652634 -0.338586 -0.2016 -0.647137" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0559748 0.0222102 0.001" pos="-0.337063 -0.558147 0.615714" quat="0.474711 0.000348686 0.21734 -0.852885" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0904475 0.0356504 0.001" pos="0.227355 -0.389563 0.608201" quat="0.998956 -0.0427986 0.0157061 0.00299835" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.107363 0.0371797 0.001" pos="0.252425 -0.42297 0.524412" quat="0.914428 0.304402 0.191293 -0.185924" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0814826 0.0260203 0.001" pos="0.257935 -0.533114 0.567378" quat="0.70871 0.638 -0.024263 -0.300161" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0515934 0.0193387 0.001" pos="-0.295589 -0.752158 0.606115" quat="0.34707 0.240617 0.417352 -0.804651" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0687461 0.0298582 0.001" pos="0.196962 -0.488262 0.637946" quat="0.92146 0.0317982 -0.185463 0.339858" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124928 0.05 0.001" pos="0.238665 -0.757709 0.574084" quat="0.906993 -0.0505993 0.112007 -0.402813" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0813545 0.0304513 0.001" pos="0.208184 -0.452127 0.636583" quat="0.798905 -0.385239 -0.122553 -0.445335" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0717301 0.0319875 0.001" pos="0.0481523 -0.37238 0.647112" quat="0.098399 0.289617 0.127723 0.943465" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0735567 0.0318526 0.001" pos="-0.0268118 -0.358447 0.601001" quat="0.0180635 -0.117388 -0.0712803 -0.99036" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.120343 0.0437194 0.001" pos="0.236666 -0.767248 0.549106" quat="0.868388 0.202351 0.122757 -0.43576" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0833955 0.0348953 0.001" pos="0.0963811 -0.507376 0.689801" quat="0.223797 0.489735 -0.0549924 0.840863" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0965352 0.040695 0.001" pos="0.179811 -0.477738 0.7152" quat="0.37268 0.585883 -0.332979 0.637946" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.122783 0.0466966 0.001" pos="-0.303296 -0.616038 0.789529" quat="-0.000606603 0.667557 0.125994 0.733821" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0435575 0.0181862 0.001" pos="0.212627 -0.690055 0.578554" quat="0.895413 0.309242 0.219578 -0.233215" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0499766 0.0213721 0.001" pos="0.136114 -0.612008 0.617475" quat="0.635874 -0.125439 0.216392 -0.73014" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.115231 0.05 0.001" pos="-0.0883895 -0.469405 0.585033" quat="0.22264 -0.0621154 0.206834 0.95068" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.113923 0.0357527 0.001" pos="-0.229904 -0.75716 0.530366" quat="0.623352 0.223737 0.323788 -0.675674" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0459765 0.015 0.001" pos="-0.229848 -0.468934 0.704549" quat="0.771913 0.0963002 -0.609309 -0.153685" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0963446 0.0429167 0.001" pos="-0.343829 -0.415741 0.617202" quat="0.147915 -0.141008 -0.0268386 0.978528" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0663745 0.0267027 0.001" pos="0.160359 -0.314445 0.564783" quat="0.516294 -0.532407 -0.355671 0.568754" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0851505 0.0342663 0.001" pos="-0.237513 -0.570486 0.68772" quat="0.519838 0.291806 -0.30484 0.742759" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0524061 0.0226518 0.001" pos="0.221047 -0.37337 0.55079" quat="0.971333 -0.0494146 0.22503 -0.0585762" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0947555 0.0421284 0.001" pos="-0.356306 -0.571078 0.627208" quat="0.386667 -0.0412661 0.195584 0.900296" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.111479 0.0413633 0.001" pos="-0.353815 -0.616708 0.556266" quat="0.0608886 -0.358299 -0.047457 0.93041" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.115396 0.05 0.001" pos="0.148462 -0.494521 0.666143" quat="0.965393 -0.0628881 -0.218045 0.128522" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0790896 0.0323106 0.001" pos="0.241222 -0.348897 0.523477" quat="0.937887 0.0289818 0.344459 0.0296025" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0782422 0.0282216 0.001" pos="0.100938 -0.284067 0.544239" quat="0.769751 -0.348177 -0.0250552 0.534442" material="leaf"/>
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
    <body name="avocado" pos="-0.00848146 -0.377791 0.536466" quat="0.99753 -0.038726 0.0585978 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214618 0.0214618 0.0243881" pos="0 0 -0.00557039" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016337 0.016337 0.022633" pos="0 0 0.00732544" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0279585 -0.000146347 2.50047e-05 0.0531488" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000146347 2.50047e-05 0.0531488 -0.000585389 0.000100019 0.0783391" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000585389 0.000100019 0.0783391 -0.00131712 0.000225043 0.103529" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0111062 -0.00190465 0.577751" xyaxes="-0.999948 0.0102139 0 -0.00054497 -0.0533532 0.998576" fovy="69.4"/>
  </worldbody>
</mujoco>
