<mujoco model="hard-v1-065">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.266229" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.266229 0.104048 -0.538064 0.463139" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.104048 -0.538064 0.463139 0.219811 -0.478075 0.571073" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.219811 -0.478075 0.571073 0.281698 -0.398686 0.628911" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.219811 -0.478075 0.571073 0.274606 -0.485916 0.671432" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.219811 -0.478075 0.571073 0.318762 -0.449261 0.59369" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.104048 -0.538064 0.463139 0.138135 -0.470773 0.583524" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.138135 -0.470773 0.583524 0.196721 -0.448567 0.644247" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.138135 -0.470773 0.583524 0.192656 -0.407124 0.641723" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.104048 -0.538064 0.463139 0.224807 -0.605791 0.551351" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.224807 -0.605791 0.551351 0.279537 -0.620383 0.640106" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.224807 -0.605791 0.551351 0.288087 -0.612232 0.633327" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.266229 0.0540033 -0.431429 0.496726" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0540033 -0.431429 0.496726 0.0352249 -0.376614 0.681281" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0352249 -0.376614 0.681281 0.00019755 -0.369737 0.7972" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0352249 -0.376614 0.681281 0.0657316 -0.356412 0.807765" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0540033 -0.431429 0.496726 0.0269238 -0.365365 0.669286" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0269238 -0.365365 0.669286 -0.0313174 -0.33394 0.77174" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0269238 -0.365365 0.669286 -0.0106779 -0.353097 0.793261" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0540033 -0.431429 0.496726 0.141755 -0.40633 0.660617" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.141755 -0.40633 0.660617 0.24277 -0.386417 0.756711" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.141755 -0.40633 0.660617 0.255017 -0.377924 0.735502" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.266229 -0.0929264 -0.46509 0.476208" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0929264 -0.46509 0.476208 -0.242496 -0.424688 0.555774" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.242496 -0.424688 0.555774 -0.290749 -0.385706 0.658692" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.242496 -0.424688 0.555774 -0.325617 -0.334361 0.610943" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.242496 -0.424688 0.555774 -0.336951 -0.433074 0.642454" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0929264 -0.46509 0.476208 -0.197881 -0.340907 0.56607" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.197881 -0.340907 0.56607 -0.257264 -0.317355 0.632584" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.197881 -0.340907 0.56607 -0.252907 -0.315116 0.627939" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.197881 -0.340907 0.56607 -0.235599 -0.313275 0.639208" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0929264 -0.46509 0.476208 -0.165275 -0.484843 0.614257" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.165275 -0.484843 0.614257 -0.25571 -0.50022 0.674034" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.165275 -0.484843 0.614257 -0.177256 -0.44299 0.70998" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.266229 -0.0522698 -0.58772 0.435028" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0522698 -0.58772 0.435028 -0.174902 -0.598014 0.514419" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.174902 -0.598014 0.514419 -0.275809 -0.58411 0.542986" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.174902 -0.598014 0.514419 -0.251606 -0.63327 0.558763" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0522698 -0.58772 0.435028 -0.136062 -0.664552 0.490824" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.136062 -0.664552 0.490824 -0.207944 -0.670666 0.554183" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.136062 -0.664552 0.490824 -0.20604 -0.689301 0.511243" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.136062 -0.664552 0.490824 -0.222024 -0.699842 0.502501" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0522698 -0.58772 0.435028 -0.139539 -0.532611 0.546408" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.139539 -0.532611 0.546408 -0.164802 -0.521718 0.646719" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.139539 -0.532611 0.546408 -0.230915 -0.469199 0.591843" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.266229 0.047305 -0.583393 0.457862" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.047305 -0.583393 0.457862 0.0911836 -0.516628 0.576476" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.0911836 -0.516628 0.576476 0.1508 -0.442484 0.631277" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.0911836 -0.516628 0.576476 0.120666 -0.517237 0.67027" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.0911836 -0.516628 0.576476 0.135608 -0.521586 0.681769" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="0.047305 -0.583393 0.457862 0.162959 -0.635816 0.528141" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="0.162959 -0.635816 0.528141 0.250426 -0.623346 0.559511" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="0.162959 -0.635816 0.528141 0.210266 -0.639988 0.606622" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.0069282" fromto="0.047305 -0.583393 0.457862 0.133025 -0.636882 0.546328" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.004" fromto="0.133025 -0.636882 0.546328 0.21632 -0.683066 0.57629" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.004" fromto="0.133025 -0.636882 0.546328 0.225984 -0.648739 0.596817" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.004" fromto="0.133025 -0.636882 0.546328 0.208722 -0.647701 0.57567" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.003" fromto="0.0335178 -0.381452 0.627267 0.0249955 -0.365197 0.619707" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.106454 0.0357026 0.001" pos="-0.23353 -0.780087 0.529007" quat="0.538926 -0.104988 0.198063 -0.811978" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0439329 0.015 0.001" pos="0.27401 -0.323333 0.724006" quat="0.800636 0.141869 0.217498 0.539954" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0906604 0.0388842 0.001" pos="-0.338355 -0.294989 0.632844" quat="0.522557 0.040713 0.29628 0.798433" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0666455 0.0297269 0.001" pos="-0.0523064 -0.401895 0.811836" quat="0.537014 -0.288234 -0.0320712 -0.792155" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0851364 0.033069 0.001" pos="0.302384 -0.703861 0.546009" quat="0.888578 0.104277 0.00689931 -0.446663" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0503207 0.0180846 0.001" pos="-0.286735 -0.446466 0.666947" quat="0.434494 -0.114419 -0.196874 0.871415" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0598213 0.020706 0.001" pos="0.243773 -0.374869 0.563105" quat="0.614532 -0.296137 0.0308311 0.730549" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109177 0.0470565 0.001" pos="0.394914 -0.510204 0.522661" quat="0.918265 0.00768934 0.300172 -0.258123" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0962081 0.0398167 0.001" pos="0.228605 -0.57079 0.725626" quat="0.213373 0.474846 0.087956 0.849269" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0479515 0.0202478 0.001" pos="-0.240068 -0.707456 0.446319" quat="0.172197 0.492392 0.102856 -0.846947" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0777476 0.0238699 0.001" pos="-0.323647 -0.630938 0.500395" quat="0.12078 -0.311514 0.305379 0.891692" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0805555 0.0279985 0.001" pos="-0.209317 -0.396602 0.645126" quat="0.462773 0.611856 0.183787 0.614569" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.114839 0.0438361 0.001" pos="0.363951 -0.576307 0.649111" quat="0.913094 -0.128284 0.132901 -0.36351" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0406408 0.0181116 0.001" pos="-0.0834195 -0.351101 0.763856" quat="0.159909 0.0502611 0.0938563 -0.981373" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0662543 0.0258893 0.001" pos="0.211696 -0.31713 0.712948" quat="0.720053 0.308552 0.220249 0.581213" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0780707 0.024848 0.001" pos="-0.356107 -0.34737 0.644012" quat="0.553778 0.0285087 -0.12122 0.8233" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0490903 0.0177947 0.001" pos="0.164008 -0.719125 0.562985" quat="0.694568 -0.0300103 -0.0222285 -0.718457" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0835167 0.0331166 0.001" pos="0.275458 -0.609551 0.514055" quat="0.786085 -0.469868 0.184623 0.356664" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.113542 0.0493004 0.001" pos="0.107524 -0.410633 0.786039" quat="0.930738 0.00575171 -0.302209 -0.205824" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0702696 0.0218395 0.001" pos="-0.281535 -0.484649 0.531438" quat="0.0130909 0.323066 -0.0302378 -0.945803" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0872698 0.038777 0.001" pos="0.244919 -0.359574 0.83447" quat="0.41192 0.538468 -0.331228 0.656249" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0883876 0.0272912 0.001" pos="0.21444 -0.453816 0.679693" quat="0.0593388 0.658681 0.0392676 0.74905" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0963121 0.034738 0.001" pos="0.217301 -0.51972 0.616919" quat="0.952214 0.303262 0.0287313 -0.0222668" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.121342 0.05 0.001" pos="0.336167 -0.600181 0.57266" quat="0.97331 0.11992 0.144251 0.132209" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.069754 0.0308226 0.001" pos="-0.222216 -0.368799 0.701827" quat="0.760693 -0.0174048 -0.475534 -0.441487" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0936093 0.0378524 0.001" pos="0.300439 -0.604067 0.534287" quat="0.924589 -0.0949603 0.27351 0.247609" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0893211 0.03557 0.001" pos="0.249273 -0.389789 0.561648" quat="0.929019 -0.0225623 0.301976 0.212663" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0986844 0.0431263 0.001" pos="-0.0975922 -0.288371 0.769917" quat="0.295804 0.087382 0.35576 0.882213" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0710292 0.0289706 0.001" pos="-0.320302 -0.584498 0.472039" quat="0.139551 -0.426486 0.271004 0.851582" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0783574 0.0319372 0.001" pos="0.239373 -0.424731 0.692008" quat="0.0487925 0.659318 0.0516664 0.748498" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0639597 0.0261242 0.001" pos="-0.313631 -0.500447 0.588287" quat="0.528917 0.141312 -0.173887 -0.818561" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0582108 0.021276 0.001" pos="-0.235134 -0.669311 0.570539" quat="0.318819 0.390784 -0.340522 0.793528" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108795 0.037008 0.001" pos="-0.119897 -0.337794 0.691136" quat="0.851793 0.0184457 0.0464704 0.521487" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0485802 0.0173901 0.001" pos="-0.290377 -0.310698 0.611372" quat="0.059739 -0.119879 0.0113519 0.990925" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.122939 0.04951 0.001" pos="0.334885 -0.320598 0.573821" quat="0.782566 -0.0537417 0.0328912 0.619371" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0426411 0.0152534 0.001" pos="0.238356 -0.684831 0.543025" quat="0.87004 0.00908742 0.321577 -0.373546" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0947331 0.0383697 0.001" pos="0.287793 -0.388552 0.515362" quat="0.824698 0.207524 0.466924 0.242466" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0638872 0.0251345 0.001" pos="0.263094 -0.310194 0.757156" quat="0.789059 -0.0787569 -0.064053 0.605872" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0542716 0.0206775 0.001" pos="-0.291989 -0.437563 0.704603" quat="0.106821 -0.692562 0.455815 -0.548798" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0689805 0.0219002 0.001" pos="-0.373359 -0.358037 0.652279" quat="0.532043 -0.0128312 -0.130123 0.836561" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.045348 0.0157259 0.001" pos="-0.227267 -0.304924 0.68161" quat="0.716462 0.446228 -0.394304 0.363439" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0687665 0.0247839 0.001" pos="0.364025 -0.592708 0.603847" quat="0.92063 0.325134 0.209687 0.0525353" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0733891 0.0236639 0.001" pos="0.275609 -0.696068 0.588599" quat="0.926761 0.125148 0.0539447 -0.35006" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0607367 0.0237444 0.001" pos="-0.235668 -0.682168 0.506036" quat="0.599612 0.0687436 0.261866 -0.753104" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0867492 0.035023 0.001" pos="-0.3358 -0.577401 0.461077" quat="0.0162673 -0.452703 -0.0408262 0.890578" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0423075 0.0157758 0.001" pos="0.117647 -0.332264 0.805347" quat="0.752861 -0.621412 -0.120717 0.180209" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.118594 0.0367875 0.001" pos="-0.351574 -0.313773 0.545241" quat="-0.0585734 -0.230233 -0.435209 0.868421" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11927 0.05 0.001" pos="0.276285 -0.488982 0.660757" quat="0.695498 0.241275 -0.0734248 0.672813" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0843258 0.0361813 0.001" pos="-0.235266 -0.795924 0.518587" quat="0.575696 -0.304823 0.238572 -0.720236" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102818 0.0339022 0.001" pos="0.200087 -0.526867 0.752986" quat="-0.10276 -0.416168 0.587146 -0.686662" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.113154 0.05 0.001" pos="0.294552 -0.369574 0.573673" quat="0.94428 -0.0767178 0.266799 0.176825" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.119974 0.0496186 0.001" pos="-0.360625 -0.555572 0.541558" quat="0.302205 -0.0694389 -0.0075488 0.95068" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102098 0.0308793 0.001" pos="-0.0386883 -0.239894 0.803866" quat="0.505762 0.35299 0.388333 0.68469" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0419803 0.0155862 0.001" pos="0.0312449 -0.392408 0.791064" quat="0.865159 -0.18187 -0.219888 -0.412399" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0574341 0.018783 0.001" pos="-0.174126 -0.60014 0.524492" quat="0.509534 -0.288011 -0.588931 0.557302" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0977479 0.033555 0.001" pos="-0.273187 -0.394546 0.688073" quat="0.19894 -0.161257 -0.528797 0.809193" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0828566 0.0328849 0.001" pos="-0.0872276 -0.409917 0.793087" quat="0.447714 -0.0623675 -0.160641 -0.877415" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0564429 0.0191523 0.001" pos="0.32736 -0.525249 0.648566" quat="0.934926 -0.167194 0.155425 -0.271666" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0406575 0.015 0.001" pos="0.257575 -0.366281 0.677214" quat="0.905207 -0.160595 0.297419 0.257588" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0824776 0.0284602 0.001" pos="-0.28095 -0.586149 0.647876" quat="0.550262 -0.0581987 0.25055 -0.794386" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0933515 0.0416207 0.001" pos="-0.0972969 -0.350333 0.762072" quat="0.099149 -0.0269343 0.0450839 0.993686" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0969693 0.0381482 0.001" pos="0.0413793 -0.516148 0.732209" quat="0.204093 0.283557 -0.501086 0.791741" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0865349 0.0313482 0.001" pos="0.159709 -0.36559 0.778218" quat="0.999572 -0.0193419 -0.00640466 -0.0210006" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.123259 0.0435887 0.001" pos="0.402539 -0.441086 0.644248" quat="0.978989 0.0651038 0.11094 0.158223" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0672678 0.0301923 0.001" pos="-0.296882 -0.443424 0.640324" quat="0.378852 -0.0730523 0.190702 0.902644" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0840799 0.032028 0.001" pos="0.137946 -0.425871 0.664743" quat="0.756696 0.169649 -0.0255842 0.630853" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121305 0.0485989 0.001" pos="0.38201 -0.673715 0.575909" quat="0.947595 -0.174079 0.193052 -0.185717" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119468 0.0369012 0.001" pos="0.375039 -0.513945 0.613299" quat="0.857124 -0.322152 -0.0837303 0.393123" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0526124 0.0232046 0.001" pos="0.197543 -0.50557 0.665027" quat="0.979083 0.151846 0.0855 0.105019" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.123844 0.05 0.001" pos="-0.342553 -0.260639 0.627834" quat="0.55206 0.0931493 0.329562 0.760224" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0691434 0.0233037 0.001" pos="-0.169061 -0.71646 0.601201" quat="0.702814 -0.314965 -0.324345 -0.549227" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0570032 0.0248047 0.001" pos="0.182611 -0.404206 0.580954" quat="0.856922 0.0540953 0.409718 0.308041" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117422 0.0428035 0.001" pos="0.199808 -0.680944 0.722857" quat="0.180444 -0.427053 0.178736 -0.867824" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0623116 0.0198125 0.001" pos="0.352032 -0.61187 0.59392" quat="0.957611 -0.21012 0.193009 0.0397345" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0875977 0.0374249 0.001" pos="-0.00756775 -0.262252 0.715951" quat="0.611858 0.110465 0.0638177 0.780611" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0850779 0.0375115 0.001" pos="0.28016 -0.446762 0.648438" quat="0.983119 -0.0436326 -0.0606407 -0.167021" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0674201 0.0203233 0.001" pos="-0.313777 -0.298169 0.617921" quat="0.100115 -0.125349 0.056001 0.985458" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0483662 0.0183077 0.001" pos="0.256132 -0.378073 0.687512" quat="0.846662 0.440593 0.298332 -0.00635153" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0484474 0.0178333 0.001" pos="-0.147186 -0.576007 0.673783" quat="0.792016 0.0974773 -0.340673 -0.497142" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0786098 0.0246684 0.001" pos="0.208223 -0.610021 0.665788" quat="0.557765 0.510276 -0.282023 0.590745" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0576806 0.0200173 0.001" pos="0.234097 -0.706233 0.640533" quat="0.703491 -0.246806 -0.205017 -0.634157" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.101593 0.0448695 0.001" pos="-0.363783 -0.333754 0.5881" quat="0.0234564 0.206526 -0.23262 -0.950097" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0560102 0.0168273 0.001" pos="-0.238061 -0.651894 0.46206" quat="0.322378 -0.181044 0.280306 0.885846" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0461497 0.0192815 0.001" pos="-0.1183 -0.546976 0.675917" quat="0.916233 0.187756 -0.316744 -0.15792" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0751216 0.0244025 0.001" pos="-0.155044 -0.433607 0.662941" quat="0.720287 -0.18795 -0.282789 0.60489" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0472832 0.0211921 0.001" pos="0.244019 -0.673413 0.566444" quat="0.905845 0.281846 0.0215999 -0.315502" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121659 0.042352 0.001" pos="-0.0691789 -0.227106 0.702877" quat="0.512644 0.125919 0.392321 0.753276" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0979624 0.029833 0.001" pos="-0.0308199 -0.440866 0.786698" quat="0.535791 -0.325159 -0.00990007 -0.779167" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0711711 0.0221204 0.001" pos="0.298969 -0.421202 0.535977" quat="0.902715 -0.178166 0.290375 0.262765" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0910594 0.0309736 0.001" pos="0.271841 -0.721472 0.632413" quat="0.725074 0.0618759 -0.154278 -0.668309" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0402627 0.0164408 0.001" pos="0.206712 -0.445587 0.6991" quat="0.823353 -0.304954 0.115216 -0.464562" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0656255 0.0244411 0.001" pos="-0.21544 -0.394461 0.61783" quat="0.768144 -0.0769611 -0.26757 0.576575" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110236 0.0391309 0.001" pos="0.327776 -0.348446 0.6793" quat="0.834978 -0.4505 0.15121 0.277484" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0726431 0.0283209 0.001" pos="-0.237524 -0.781428 0.530517" quat="0.59256 -0.245853 0.0479186 -0.765593" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.120121 0.0465086 0.001" pos="-0.273192 -0.365112 0.666305" quat="0.314065 -0.182711 -0.323828 0.873564" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.123899 0.05 0.001" pos="-0.237693 -0.491393 0.804848" quat="0.712671 0.120846 -0.674778 0.148902" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0992669 0.0309362 0.001" pos="0.0921556 -0.389246 0.705497" quat="0.35044 0.390195 -0.0645165 0.848986" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.086075 0.0259701 0.001" pos="0.248053 -0.303429 0.671451" quat="0.836163 -0.061876 0.152466 0.523218" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.110394 0.0332123 0.001" pos="0.331482 -0.597188 0.667586" quat="0.683292 0.512482 -0.302296 -0.423191" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0431513 0.0173626 0.001" pos="0.186276 -0.394407 0.643859" quat="0.690679 0.0914032 -0.0131076 0.717242" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0699843 0.0231757 0.001" pos="-0.302359 -0.516778 0.505451" quat="0.411347 -0.344883 -0.190551 0.821912" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.097871 0.041162 0.001" pos="0.215523 -0.472999 0.637345" quat="0.979654 -0.014592 0.0168818 0.199449" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0475227 0.0211468 0.001" pos="-0.307267 -0.377478 0.642452" quat="0.606162 0.279459 -0.101748 0.737643" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0716533 0.0262312 0.001" pos="-0.329622 -0.453328 0.694989" quat="0.415638 -0.313241 0.109538 -0.846833" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0934704 0.0369029 0.001" pos="-0.279624 -0.517112 0.65885" quat="0.697456 -0.217099 -0.20955 -0.650009" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0733713 0.0229709 0.001" pos="-0.0784302 -0.351068 0.721569" quat="0.0568591 -0.0126278 0.359027 0.931508" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0648475 0.0291363 0.001" pos="-0.263402 -0.575324 0.670823" quat="0.612682 0.00814039 -0.0600647 -0.788002" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.124235 0.043242 0.001" pos="0.315093 -0.753262 0.634249" quat="0.751318 -0.27329 0.208174 -0.563469" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0690659 0.0221453 0.001" pos="0.232921 -0.616445 0.529729" quat="0.949324 0.136924 0.199004 0.20108" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0794872 0.0269145 0.001" pos="0.262301 -0.659843 0.501514" quat="0.889 -0.169727 0.425277 0.00319237" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0715078 0.024341 0.001" pos="-0.31216 -0.37505 0.62803" quat="0.274978 -0.229422 0.523432 -0.773157" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0544292 0.0193246 0.001" pos="0.0540745 -0.333742 0.813214" quat="0.922169 0.0371599 -0.243019 0.298606" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0543255 0.0238125 0.001" pos="-0.227662 -0.43542 0.652296" quat="0.718189 -0.0875435 -0.638941 0.261332" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0580696 0.0243172 0.001" pos="-0.292232 -0.447144 0.688528" quat="0.641841 -0.47856 -0.384516 -0.45953" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0521713 0.0191225 0.001" pos="-0.252788 -0.262047 0.590009" quat="0.560508 -0.200805 -0.0764687 0.799788" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.100751 0.0432729 0.001" pos="0.165199 -0.347443 0.680511" quat="0.57222 0.267113 0.0247073 0.774987" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0566793 0.0250756 0.001" pos="0.0926154 -0.582247 0.657821" quat="0.619991 -0.0388738 -0.231535 -0.74866" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0879008 0.0342822 0.001" pos="0.331874 -0.705264 0.62961" quat="0.841109 -0.0736828 0.0678363 -0.531512" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.107773 0.036268 0.001" pos="-0.0835801 -0.263643 0.686526" quat="0.39857 -0.113393 0.103963 0.904144" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0815157 0.0282525 0.001" pos="-0.408095 -0.371741 0.632829" quat="0.202166 -0.0754292 -0.300051 -0.929198" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0463162 0.0185383 0.001" pos="0.278385 -0.3605 0.585173" quat="0.669985 -0.313341 0.119231 0.66236" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0954024 0.0410019 0.001" pos="-0.15243 -0.417022 0.623729" quat="0.707119 0.101489 -0.00902782 0.699715" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0997969 0.0365617 0.001" pos="-0.305213 -0.489462 0.687963" quat="0.605127 -0.039818 -0.409901 -0.681335" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.059187 0.0239015 0.001" pos="0.17668 -0.722141 0.605843" quat="0.41259 -0.565527 0.222908 -0.678425" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.063417 0.0278174 0.001" pos="-0.170796 -0.371587 0.684096" quat="0.613614 -0.392365 -0.272548 0.628685" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0906511 0.0359878 0.001" pos="0.0802316 -0.257467 0.784778" quat="0.773822 0.0396668 0.00286847 0.632153" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.122067 0.0448683 0.001" pos="-0.326978 -0.42857 0.653521" quat="0.440251 -0.134073 0.0106355 -0.887745" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0428884 0.015 0.001" pos="0.326815 -0.481604 0.650339" quat="0.991816 -0.00895618 0.12276 0.0339177" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.055799 0.0184323 0.001" pos="-0.281082 -0.306479 0.642847" quat="0.816641 0.109344 -0.323896 0.465008" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0985445 0.0369959 0.001" pos="0.281079 -0.522791 0.531707" quat="0.830705 -0.0234749 0.107944 0.545643" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0413232 0.0158303 0.001" pos="-0.2489 -0.691652 0.545147" quat="-0.0174668 0.43346 0.134291 0.89094" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0696352 0.0260423 0.001" pos="0.218827 -0.438114 0.70317" quat="0.444594 0.238634 -0.343093 0.792261" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0588325 0.0203814 0.001" pos="-0.253226 -0.716265 0.563458" quat="0.142504 -0.484268 0.00435464 -0.863225" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0586302 0.0245373 0.001" pos="-0.221865 -0.508528 0.510864" quat="0.217153 -0.28945 0.486908 0.794974" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.104946 0.0401974 0.001" pos="0.182803 -0.404332 0.845951" quat="0.233338 -0.553399 -0.227655 -0.76647" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0723509 0.0240914 0.001" pos="-0.210197 -0.391791 0.574346" quat="0.73043 -0.10932 -0.0135316 0.674046" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.043819 0.0160762 0.001" pos="0.159117 -0.43187 0.678549" quat="0.276431 0.476612 -0.0856638 0.830114" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0414801 0.0178334 0.001" pos="0.230289 -0.623595 0.660742" quat="0.118079 -0.420126 -0.103295 -0.893802" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0823715 0.0317949 0.001" pos="0.307457 -0.64032 0.485382" quat="0.905888 -0.0890971 0.410988 -0.0501676" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.116301 0.0466012 0.001" pos="0.323591 -0.311441 0.691347" quat="0.883391 -0.252392 0.136836 0.370397" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.117131 0.04298 0.001" pos="0.384159 -0.379993 0.553671" quat="0.923932 -0.245696 0.234886 0.17553" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0822824 0.0307658 0.001" pos="0.261184 -0.309588 0.595676" quat="0.600735 -0.183536 0.0470658 0.776671" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0510359 0.0167106 0.001" pos="-0.0575435 -0.313139 0.775229" quat="0.333194 0.0184786 0.127192 0.934057" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0535459 0.0190934 0.001" pos="-0.257447 -0.249901 0.624893" quat="0.511025 0.281934 0.539265 0.607091" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0867713 0.0362658 0.001" pos="0.252073 -0.438255 0.805329" quat="0.676787 -0.361005 -0.306776 -0.563493" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.10437 0.0319237 0.001" pos="-0.263474 -0.519755 0.544625" quat="0.385513 0.0185335 -0.255653 0.886385" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0741102 0.0253822 0.001" pos="-0.194658 -0.23898 0.629709" quat="0.753705 0.306322 0.126866 0.567451" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0634408 0.0246248 0.001" pos="0.316799 -0.413246 0.702512" quat="0.936011 0.133022 0.1867 -0.267079" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0691431 0.0297506 0.001" pos="0.324556 -0.542844 0.61448" quat="0.888988 -0.0579972 -0.0157848 0.453969" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.115313 0.0365569 0.001" pos="0.234599 -0.551737 0.663603" quat="0.774575 0.213725 -0.262337 0.534354" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0442676 0.0172505 0.001" pos="-0.263956 -0.463288 0.718633" quat="0.58316 0.280128 -0.327999 0.688381" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0989523 0.0302807 0.001" pos="-0.107559 -0.373477 0.73619" quat="0.0694026 -0.00342701 0.32558 -0.942958" material="leaf"/>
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
    <body name="avocado" pos="0.0310172 -0.379003 0.531053" quat="0.998916 -0.0434187 -0.0167927 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216404 0.0216404 0.0226705" pos="0 0 -0.00875184" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0138998 0.0138998 0.0199131" pos="0 0 0.0115093" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0294224 -0.000335991 0.000672823 0.0495047" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000335991 0.000672823 0.0495047 -0.00134396 0.00269129 0.0695871" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00134396 0.00269129 0.0695871 -0.00302392 0.00605541 0.0896694" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0514976 -0.0585433 0.569442" xyaxes="-0.997964 0.0637792 0 -0.00757092 -0.118464 0.99293" fovy="69.4"/>
  </worldbody>
</mujoco>
