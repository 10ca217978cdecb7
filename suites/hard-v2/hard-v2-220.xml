<mujoco model="hard-v2-220">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.31806" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.31806 0.0648751 -0.561509 0.475484" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0648751 -0.561509 0.475484 0.166212 -0.597992 0.527459" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.166212 -0.597992 0.527459 0.257256 -0.604458 0.531023" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.166212 -0.597992 0.527459 0.206452 -0.608449 0.59572" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.166212 -0.597992 0.527459 0.249444 -0.60545 0.530375" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0648751 -0.561509 0.475484 0.0555238 -0.605095 0.580292" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0555238 -0.605095 0.580292 0.0788376 -0.640523 0.642626" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0555238 -0.605095 0.580292 0.0189242 -0.600563 0.657029" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.31806 0.064321 -0.454224 0.489271" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.064321 -0.454224 0.489271 0.141103 -0.419144 0.582659" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.141103 -0.419144 0.582659 0.165965 -0.411444 0.654037" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.141103 -0.419144 0.582659 0.157365 -0.364495 0.66099" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.141103 -0.419144 0.582659 0.167979 -0.391674 0.668419" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.064321 -0.454224 0.489271 0.0449861 -0.382186 0.592063" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0449861 -0.382186 0.592063 0.0279374 -0.320386 0.620571" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0449861 -0.382186 0.592063 0.0739248 -0.325734 0.638041" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.064321 -0.454224 0.489271 0.146676 -0.418936 0.570676" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.146676 -0.418936 0.570676 0.227588 -0.418579 0.60854" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.146676 -0.418936 0.570676 0.206746 -0.424993 0.613596" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.31806 -0.0437503 -0.521753 0.478734" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0437503 -0.521753 0.478734 -0.0405456 -0.498788 0.591059" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0405456 -0.498788 0.591059 -0.0143676 -0.489709 0.669545" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0405456 -0.498788 0.591059 -0.0237669 -0.488945 0.659523" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0405456 -0.498788 0.591059 -0.0826563 -0.48093 0.653555" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0437503 -0.521753 0.478734 -0.029624 -0.544775 0.609817" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.029624 -0.544775 0.609817 -0.00773586 -0.58385 0.70319" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.029624 -0.544775 0.609817 -0.0138106 -0.588294 0.702917" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0437503 -0.521753 0.478734 -0.0386407 -0.470375 0.574363" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0386407 -0.470375 0.574363 -0.0562536 -0.41065 0.61256" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0386407 -0.470375 0.574363 -0.033731 -0.411568 0.62139" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.31806 0.00149267 -0.599953 0.450912" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.00149267 -0.599953 0.450912 -0.0170538 -0.550941 0.572174" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0170538 -0.550941 0.572174 -0.0132604 -0.49799 0.632601" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0170538 -0.550941 0.572174 -0.049872 -0.49046 0.641569" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0170538 -0.550941 0.572174 -0.00261829 -0.528796 0.669288" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.00149267 -0.599953 0.450912 0.00378759 -0.71649 0.470968" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.00378759 -0.71649 0.470968 -0.0444982 -0.792585 0.473414" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.00378759 -0.71649 0.470968 -0.000120658 -0.791732 0.438603" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.00378759 -0.71649 0.470968 0.0412314 -0.801927 0.470943" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.00149267 -0.599953 0.450912 -0.0728628 -0.61951 0.53731" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0728628 -0.61951 0.53731 -0.118452 -0.584467 0.591661" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0728628 -0.61951 0.53731 -0.126609 -0.650061 0.571594" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.151898 -0.382865 0.634659 0.0173528 -0.345858 0.636773" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0614146 0.0270593 0.001" pos="-0.00341925 -0.837092 0.439778" quat="0.82968 -0.087547 0.309006 -0.456599" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.051243 0.0167067 0.001" pos="0.0688994 -0.295302 0.663246" quat="0.863241 0.237568 -0.296247 0.332586" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0965136 0.0386318 0.001" pos="-0.135513 -0.35947 0.555779" quat="0.281438 -0.245816 0.0575871 0.92577" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0760061 0.030176 0.001" pos="-0.0699915 -0.608642 0.639399" quat="0.0375181 0.100385 -0.0714926 -0.991667" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.082353 0.0294755 0.001" pos="0.0654891 -0.247429 0.568179" quat="0.832184 -0.0182652 0.313307 0.457138" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0697968 0.0286338 0.001" pos="0.249433 -0.550303 0.47724" quat="0.8306 -0.259329 0.230332 0.43566" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0691385 0.0277685 0.001" pos="0.275404 -0.606033 0.552236" quat="0.801753 -0.581025 0.115691 0.07885" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.112023 0.0481846 0.001" pos="-0.110972 -0.534933 0.732446" quat="0.181185 -0.321147 0.0124073 -0.929453" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.115082 0.05 0.001" pos="0.0229058 -0.603479 0.699834" quat="0.712315 -0.414735 0.106291 -0.556151" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0965078 0.0429366 0.001" pos="0.223388 -0.328285 0.613863" quat="0.881891 0.185772 0.114063 0.418027" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.104003 0.0384716 0.001" pos="0.00813246 -0.882159 0.4867" quat="0.725161 0.0635623 -0.279022 -0.626297" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.115896 0.0490387 0.001" pos="-0.10678 -0.548294 0.736351" quat="0.282843 -0.282431 -0.131774 -0.907121" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0909738 0.0320555 0.001" pos="-0.176702 -0.654111 0.646314" quat="0.335368 -0.335697 0.105821 -0.873863" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0829308 0.0301096 0.001" pos="0.255208 -0.337596 0.65505" quat="0.78917 0.153635 -0.19471 0.561868" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0945778 0.0305206 0.001" pos="-0.111374 -0.57304 0.7055" quat="0.600198 0.0933941 -0.491956 -0.623714" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111739 0.0353116 0.001" pos="-0.228828 -0.579988 0.534653" quat="0.0391649 -0.20215 0.0178931 0.978408" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123308 0.0402077 0.001" pos="-0.00663186 -0.890475 0.383343" quat="0.634546 0.483986 0.0554909 -0.600025" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0523361 0.0158752 0.001" pos="0.102074 -0.801227 0.454698" quat="0.89077 0.43333 0.0821261 -0.109591" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0547247 0.0237165 0.001" pos="0.234265 -0.668812 0.581438" quat="0.81572 0.255047 -0.0983053 -0.509793" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.102254 0.0320348 0.001" pos="-0.162602 -0.507682 0.521242" quat="0.289834 -0.417942 -0.329328 0.795527" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.097388 0.0315658 0.001" pos="0.0248826 -0.365883 0.676152" quat="0.926328 0.0536671 -0.291976 0.231917" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121092 0.0427895 0.001" pos="-0.130364 -0.546829 0.728842" quat="0.00630718 0.307887 0.159517 0.937934" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.044963 0.0151972 0.001" pos="-0.104118 -0.697801 0.587451" quat="0.768237 -0.0506719 -0.211097 -0.602231" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.123183 0.05 0.001" pos="0.065822 -0.667701 0.625178" quat="0.823634 -0.361794 0.270183 -0.343124" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0555433 0.0193621 0.001" pos="-0.0390075 -0.31655 0.621482" quat="0.0526906 0.0782023 0.565869 0.819085" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0836225 0.0311457 0.001" pos="0.0667158 -0.526743 0.666209" quat="0.95186 0.233216 -0.0867354 -0.179027" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0660486 0.0226412 0.001" pos="-0.0694927 -0.817614 0.400491" quat="0.193678 0.555242 0.0040342 -0.808813" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.119345 0.0363002 0.001" pos="0.193185 -0.413396 0.746751" quat="0.0977772 0.663302 -0.0441014 0.740625" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0656927 0.0256599 0.001" pos="0.00291266 -0.5298 0.755929" quat="0.716097 0.301378 -0.208718 0.593981" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0634602 0.0219169 0.001" pos="0.0600966 -0.611384 0.697855" quat="0.855662 -0.492358 0.0891004 -0.132239" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0428589 0.018341 0.001" pos="0.25743 -0.630184 0.579091" quat="0.968349 0.0532792 0.137307 -0.201517" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0906117 0.0403444 0.001" pos="0.291147 -0.416673 0.55066" quat="0.948295 0.0179496 0.31488 0.0355764" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0999504 0.040811 0.001" pos="0.23025 -0.533779 0.621057" quat="0.798093 0.0402468 -0.103065 -0.592288" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.105351 0.0416438 0.001" pos="-0.00512633 -0.778902 0.329817" quat="0.167435 0.667655 0.103977 -0.717908" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11901 0.05 0.001" pos="-0.242066 -0.622589 0.563694" quat="0.108879 0.120097 -0.235569 -0.958243" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0965126 0.0289985 0.001" pos="0.225992 -0.320452 0.642178" quat="0.876437 -0.120538 -0.0474101 0.463769" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.102391 0.0308058 0.001" pos="0.0524364 -0.573497 0.731898" quat="0.541056 0.324839 -0.3359 0.69922" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0550814 0.0168778 0.001" pos="0.039287 -0.847157 0.519089" quat="0.708845 0.0383167 -0.510791 -0.484936" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0746156 0.0278543 0.001" pos="0.262423 -0.645366 0.587319" quat="0.890001 0.0067403 -0.367676 -0.269568" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0661237 0.0209508 0.001" pos="0.00453927 -0.269519 0.561867" quat="0.450269 -0.39121 0.113175 0.794609" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0479735 0.0151475 0.001" pos="0.251641 -0.47385 0.60143" quat="0.730734 -0.451102 0.302692 -0.413416" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0755942 0.031522 0.001" pos="0.157419 -0.343644 0.668294" quat="0.682333 -0.70373 -0.0461738 -0.192493" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0993608 0.0405242 0.001" pos="0.253524 -0.323476 0.637772" quat="0.82651 -0.1463 -0.216169 0.498747" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0738356 0.0276545 0.001" pos="0.176937 -0.685064 0.623352" quat="0.481273 -0.355163 0.170529 -0.783043" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.068277 0.0283938 0.001" pos="-0.121157 -0.416643 0.664316" quat="0.0934469 -0.318483 -0.161371 -0.929406" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0548312 0.024366 0.001" pos="-0.104406 -0.541509 0.674756" quat="0.519492 -0.211936 -0.0391046 -0.826851" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0771753 0.0333921 0.001" pos="0.0326718 -0.628277 0.62066" quat="0.816901 0.365447 -0.0753282 -0.439826" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0405589 0.0159008 0.001" pos="0.187921 -0.374536 0.612673" quat="0.786007 0.141081 -0.243007 0.550669" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.111804 0.0390033 0.001" pos="-0.188073 -0.667802 0.657139" quat="0.308358 -0.361099 0.173155 -0.862868" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0400053 0.0154881 0.001" pos="0.219259 -0.425672 0.654739" quat="0.683598 -0.327487 -0.546947 -0.355381" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0817601 0.0280268 0.001" pos="0.0416997 -0.64872 0.655974" quat="0.836927 0.297878 -0.0430648 -0.45713" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123716 0.0421345 0.001" pos="0.0825019 -0.444403 0.729413" quat="0.261607 -0.440258 -0.0979218 -0.853314" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0872093 0.026986 0.001" pos="-0.047664 -0.804836 0.350618" quat="0.0367572 0.515206 -0.0872918 -0.851817" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0551412 0.0194951 0.001" pos="-0.147063 -0.610337 0.618347" quat="0.318629 0.424902 -0.0636406 0.844916" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0864092 0.0288732 0.001" pos="-0.0389418 -0.396461 0.605119" quat="0.738074 -0.0955912 0.159491 0.648592" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0850334 0.034908 0.001" pos="0.0218131 -0.4726 0.70522" quat="0.849023 0.354624 -0.297458 0.254794" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10975 0.0375115 0.001" pos="-0.125599 -0.345076 0.581909" quat="0.353797 -0.1072 0.0339863 0.928537" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0696033 0.025134 0.001" pos="-0.0364782 -0.540275 0.642579" quat="0.390159 -0.050828 0.00364323 0.919336" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.108123 0.0406231 0.001" pos="-0.216474 -0.653989 0.603945" quat="0.290556 0.00149586 -0.248297 -0.92408" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0623012 0.0206731 0.001" pos="-0.0498154 -0.545671 0.707456" quat="0.302226 -0.432293 0.267573 -0.806342" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0883588 0.039134 0.001" pos="0.0568564 -0.514247 0.69335" quat="0.617932 0.531433 0.135001 0.563484" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0871951 0.0354326 0.001" pos="0.320732 -0.549613 0.586797" quat="0.829331 -0.366433 -0.394992 0.148046" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109944 0.0442588 0.001" pos="-0.0210712 -0.701587 0.672497" quat="0.275852 -0.210728 0.0833313 -0.934107" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0563853 0.0248549 0.001" pos="0.0128064 -0.650811 0.689403" quat="0.799651 -0.0666434 0.168476 -0.57248" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0754236 0.0274972 0.001" pos="0.0569972 -0.630841 0.667155" quat="0.885782 0.316565 -0.0254517 -0.338422" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0414319 0.015 0.001" pos="0.13518 -0.63735 0.64239" quat="0.99881 0.0397892 0.00320262 0.0280202" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0652435 0.0269267 0.001" pos="0.00366397 -0.563927 0.691159" quat="0.78647 -0.0265007 -0.177566 -0.59096" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103832 0.0340145 0.001" pos="-0.0985859 -0.748025 0.528466" quat="0.692483 -0.00968801 0.144562 -0.706735" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.110788 0.0492672 0.001" pos="0.10871 -0.284421 0.671756" quat="0.517493 0.120318 0.0606608 0.845012" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104669 0.0418956 0.001" pos="0.0472973 -0.335148 0.652728" quat="0.251637 0.0927099 -0.119359 0.955948" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0983754 0.0420877 0.001" pos="-0.225407 -0.591651 0.554743" quat="0.0890628 0.142763 0.35239 -0.920602" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.089938 0.0292452 0.001" pos="0.268885 -0.517371 0.505328" quat="0.836818 -0.280532 -0.0216003 0.469651" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0949623 0.0411268 0.001" pos="0.00721462 -0.674995 0.648456" quat="0.777668 0.00768143 0.111796 -0.618608" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0958073 0.0370439 0.001" pos="-0.159197 -0.677141 0.610295" quat="0.419457 -0.142984 -0.247086 -0.861719" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.114729 0.04032 0.001" pos="-0.0605832 -0.702929 0.662457" quat="0.439788 0.0122665 -0.0725307 -0.895084" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0526369 0.0186865 0.001" pos="0.0974493 -0.382262 0.675284" quat="-0.0841116 0.29891 0.260177 0.914268" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.107316 0.0324366 0.001" pos="0.0677583 -0.368916 0.582339" quat="0.823868 0.492421 0.222167 0.171479" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.052975 0.0164491 0.001" pos="0.221261 -0.450621 0.656091" quat="0.951076 0.0628018 -0.0409615 -0.299722" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.086211 0.0353442 0.001" pos="0.0792247 -0.621784 0.676748" quat="0.827917 -0.51083 0.168938 -0.158324" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0933188 0.0324629 0.001" pos="0.302073 -0.680078 0.467729" quat="0.83221 -0.119593 0.403022 -0.361522" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111639 0.0390437 0.001" pos="0.115513 -0.599084 0.693303" quat="0.993079 -0.0907664 0.0123969 -0.0735035" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0538738 0.0184688 0.001" pos="-0.0397528 -0.637907 0.679885" quat="0.538006 -0.12792 0.203323 -0.807989" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0961209 0.042097 0.001" pos="-0.0143061 -0.388481 0.615427" quat="0.786855 -0.202219 -0.000355934 0.583067" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0411796 0.015 0.001" pos="0.11135 -0.395667 0.668177" quat="0.00693688 -0.386327 0.190153 -0.902522" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0951872 0.041288 0.001" pos="-0.215385 -0.639672 0.508893" quat="0.0690821 -0.285057 0.0875298 0.952002" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0975417 0.0384495 0.001" pos="-0.15982 -0.416539 0.596304" quat="0.081305 0.0245019 0.303061 0.94918" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0409291 0.0150738 0.001" pos="0.11518 -0.311892 0.606669" quat="0.925786 -0.214805 0.186055 0.249326" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0667695 0.0202318 0.001" pos="-0.0568166 -0.358169 0.56862" quat="0.601109 0.0642202 0.49778 0.6219" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0543615 0.0216714 0.001" pos="0.211067 -0.392029 0.692502" quat="0.751254 -0.572532 -0.0953359 -0.314222" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0939446 0.038689 0.001" pos="-0.0359186 -0.854139 0.471947" quat="0.466582 0.0758591 -0.150923 -0.868199" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0726444 0.0295196 0.001" pos="0.171645 -0.542244 0.631224" quat="0.521363 0.318039 -0.146556 0.778173" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0710284 0.0285696 0.001" pos="-0.0795583 -0.441628 0.581606" quat="0.507088 -0.141722 0.250746 0.812344" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0721421 0.0299966 0.001" pos="0.214474 -0.304054 0.634929" quat="0.908049 0.0558898 0.18747 0.370375" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0437036 0.015806 0.001" pos="0.224377 -0.413963 0.648771" quat="0.865346 0.498696 0.0281839 -0.0410352" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0722898 0.0255388 0.001" pos="0.00210357 -0.668015 0.68553" quat="0.73567 0.138154 -0.0098313 -0.663028" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0933629 0.0299921 0.001" pos="0.100448 -0.58322 0.70938" quat="0.933282 0.357993 -0.0256343 0.0129512" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0483802 0.0210822 0.001" pos="0.0256853 -0.408249 0.623348" quat="0.969816 0.189931 -0.0668967 0.137506" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.115766 0.0437292 0.001" pos="-0.00852922 -0.626401 0.738893" quat="0.0332554 0.406 0.0583521 0.911402" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0758017 0.0263869 0.001" pos="0.226961 -0.42435 0.691637" quat="0.755976 -0.0443857 -0.648218 -0.0796498" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0667876 0.0231373 0.001" pos="-0.171059 -0.601134 0.533532" quat="0.033594 -0.185681 0.133675 0.972895" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0564914 0.0242701 0.001" pos="0.257154 -0.656855 0.49458" quat="0.823866 0.174213 0.192885 -0.503676" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.10534 0.0397997 0.001" pos="-0.0708228 -0.328671 0.529355" quat="0.585822 -0.294043 0.186445 0.73184" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0467834 0.0158353 0.001" pos="0.0259523 -0.535311 0.674745" quat="0.912965 -0.021267 -0.0618621 -0.402761" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0531228 0.0203106 0.001" pos="0.130371 -0.425295 0.714201" quat="0.303688 -0.362968 -0.055717 -0.87916" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.109127 0.0449895 0.001" pos="-0.187061 -0.703894 0.482121" quat="0.321191 0.336393 0.124376 -0.876474" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0822438 0.0307803 0.001" pos="0.0622948 -0.831537 0.3824" quat="0.751624 0.226934 0.492226 -0.375867" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.1066 0.0414536 0.001" pos="0.184244 -0.589995 0.652979" quat="0.938004 -0.278567 -0.154489 0.13668" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0928591 0.0416227 0.001" pos="-0.0736805 -0.668392 0.714919" quat="0.388216 -0.208782 0.312476 -0.841461" material="leaf"/>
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
    <body name="avocado" pos="0.0118995 -0.366881 0.5526" quat="0.996389 -0.042851 -0.0733003 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205736 0.0205736 0.0253572" pos="0 0 -3.1338e-05" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.020541 0.020541 0.0253473" pos="0 0 4.12116e-05" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233885 0.00198022 0.00153238 0.0435783" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00198022 0.00153238 0.0435783 0.00792089 0.00612954 0.0637681" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00792089 0.00612954 0.0637681 0.017822 0.0137915 0.0839579" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0197584 -0.0980674 0.585617" xyaxes="-0.998161 -0.0606262 0 0.00420836 -0.0692872 0.997588" fovy="69.4"/>
  </worldbody>
</mujoco>
