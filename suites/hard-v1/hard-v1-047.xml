<mujoco model="hard-v1-047">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.309545" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.309545 -0.0696874 -0.613184 0.573231" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0696874 -0.613184 0.573231 -0.204161 -0.702709 0.73101" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.204161 -0.702709 0.73101 -0.314551 -0.808477 0.786094" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.204161 -0.702709 0.73101 -0.253253 -0.793777 0.858066" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0696874 -0.613184 0.573231 -0.219899 -0.618037 0.74595" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.219899 -0.618037 0.74595 -0.335389 -0.586107 0.834501" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.219899 -0.618037 0.74595 -0.318349 -0.567041 0.834277" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0696874 -0.613184 0.573231 -0.189788 -0.690447 0.711671" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.189788 -0.690447 0.711671 -0.300117 -0.704014 0.792424" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.189788 -0.690447 0.711671 -0.244925 -0.697612 0.820308" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.309545 0.0588974 -0.587604 0.486391" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0588974 -0.587604 0.486391 0.157229 -0.667626 0.559608" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.157229 -0.667626 0.559608 0.255739 -0.691341 0.605217" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.157229 -0.667626 0.559608 0.194649 -0.738795 0.609973" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.157229 -0.667626 0.559608 0.249583 -0.66866 0.627539" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0588974 -0.587604 0.486391 0.07692 -0.549174 0.610461" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.07692 -0.549174 0.610461 0.139132 -0.541751 0.689822" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.07692 -0.549174 0.610461 0.0534055 -0.51301 0.705511" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.07692 -0.549174 0.610461 0.0799797 -0.56379 0.710702" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0588974 -0.587604 0.486391 0.16696 -0.627037 0.534534" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.16696 -0.627037 0.534534 0.230077 -0.605188 0.595068" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.16696 -0.627037 0.534534 0.210111 -0.682122 0.570896" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.16696 -0.627037 0.534534 0.256273 -0.66284 0.533307" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.309545 0.160998 -0.551766 0.547877" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.160998 -0.551766 0.547877 0.343621 -0.604145 0.658928" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.343621 -0.604145 0.658928 0.438868 -0.632993 0.794255" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.343621 -0.604145 0.658928 0.49193 -0.643133 0.67369" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.160998 -0.551766 0.547877 0.34285 -0.526188 0.633693" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.34285 -0.526188 0.633693 0.466731 -0.507376 0.637538" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.34285 -0.526188 0.633693 0.432895 -0.455321 0.733766" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.34285 -0.526188 0.633693 0.438202 -0.524622 0.758398" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.309545 0.000168019 -0.430102 0.54323" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.000168019 -0.430102 0.54323 -0.0100224 -0.302881 0.651755" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.0100224 -0.302881 0.651755 -0.0223398 -0.272271 0.671407" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.0100224 -0.302881 0.651755 -0.0031771 -0.280938 0.70391" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.000168019 -0.430102 0.54323 -0.00520104 -0.412351 0.696649" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.00520104 -0.412351 0.696649 0.0318012 -0.369333 0.775995" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.00520104 -0.412351 0.696649 0.0521808 -0.394241 0.80366" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.00520104 -0.412351 0.696649 -0.00531142 -0.332252 0.775641" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.309545 -0.0450956 -0.491702 0.46672" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0450956 -0.491702 0.46672 -0.052537 -0.424759 0.56331" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.052537 -0.424759 0.56331 -0.0874928 -0.391985 0.643015" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.052537 -0.424759 0.56331 -0.0158625 -0.377484 0.635369" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0450956 -0.491702 0.46672 -0.0858497 -0.41891 0.543755" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0858497 -0.41891 0.543755 -0.129456 -0.369507 0.573945" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0858497 -0.41891 0.543755 -0.108849 -0.354567 0.555264" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0858497 -0.41891 0.543755 -0.133079 -0.387596 0.608157" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="-0.0052256 -0.394528 0.714225 -0.00766 -0.35489 0.674028" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.116214 0.0457397 0.001" pos="0.100897 -0.444331 0.75913" quat="0.7352 0.198693 -0.0904569 0.641732" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0958143 0.0356482 0.001" pos="-0.0247933 -0.549917 0.744018" quat="0.0945403 0.135354 -0.210551 0.96354" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.124069 0.0451411 0.001" pos="-0.124264 -0.505536 0.704828" quat="0.36831 -0.456115 0.214753 -0.781146" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0476797 0.0208516 0.001" pos="0.0274481 -0.446875 0.81764" quat="0.447861 -0.451132 0.099855 -0.76546" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0560851 0.0180603 0.001" pos="0.461966 -0.684797 0.703245" quat="0.824302 -0.0250403 -0.28454 -0.488811" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0932292 0.0411192 0.001" pos="0.105073 -0.668629 0.720324" quat="0.596533 -0.509977 0.35797 -0.505895" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.102356 0.0452008 0.001" pos="0.328543 -0.735385 0.574208" quat="0.831067 0.397226 0.0807219 -0.380819" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102477 0.032589 0.001" pos="-0.34352 -0.812864 0.784126" quat="0.473935 0.301096 -0.389358 -0.730155" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0597344 0.0263743 0.001" pos="-0.322447 -0.537135 0.889451" quat="0.73478 0.216071 -0.339823 0.545831" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0653124 0.0217775 0.001" pos="0.262879 -0.714872 0.633459" quat="0.976291 -0.0394371 -0.194511 0.0864067" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0489215 0.0156329 0.001" pos="-0.203257 -0.824245 0.834594" quat="0.898748 -0.0102979 -0.030357 -0.437293" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.089629 0.0281184 0.001" pos="0.107765 -0.466072 0.71369" quat="0.631185 0.489645 0.150611 0.582382" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0942569 0.0313124 0.001" pos="-0.362217 -0.540894 0.740969" quat="0.242016 -0.338201 -0.13525 0.899308" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.120594 0.05 0.001" pos="0.396452 -0.754801 0.774011" quat="0.577149 -0.3712 0.254284 -0.681506" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.076131 0.0237173 0.001" pos="-0.308475 -0.746816 0.758519" quat="0.0540261 0.0952843 -0.376401 -0.919959" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0858879 0.0258484 0.001" pos="0.13189 -0.817357 0.618192" quat="0.432551 -0.0431419 -0.00435625 -0.900566" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.112385 0.0337782 0.001" pos="-0.174068 -0.607105 0.858234" quat="0.800437 0.245784 -0.222165 0.499533" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0545658 0.0206458 0.001" pos="-0.298092 -0.658529 0.81977" quat="0.558303 -0.0314575 -0.39467 -0.729071" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0907233 0.0369079 0.001" pos="0.181874 -0.553289 0.705666" quat="0.921947 -0.368906 -0.117075 -0.0146745" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.088109 0.0360205 0.001" pos="0.32167 -0.612112 0.607908" quat="0.852842 0.303937 0.128881 0.404566" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0867704 0.0319662 0.001" pos="0.30458 -0.653681 0.595875" quat="0.919017 -0.345738 -0.167088 0.0891841" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0850703 0.0341744 0.001" pos="0.490736 -0.531151 0.550746" quat="0.794178 0.321191 0.421037 -0.29807" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.052991 0.0208611 0.001" pos="0.157879 -0.56855 0.61431" quat="0.952292 -0.192318 0.199171 -0.128394" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0772406 0.0277313 0.001" pos="-0.283721 -0.76985 0.783454" quat="0.453116 -0.00234072 0.0785524 -0.887981" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0740901 0.0321107 0.001" pos="0.229626 -0.743772 0.532721" quat="0.837872 -0.124864 0.344643 -0.404475" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0567176 0.0205088 0.001" pos="-0.0144127 -0.415464 0.642119" quat="0.859562 0.334165 -0.365806 0.125191" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0651941 0.0214226 0.001" pos="0.514793 -0.709514 0.634935" quat="0.79655 0.0897684 0.24172 -0.546828" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0706425 0.0213318 0.001" pos="0.0665199 -0.393134 0.62896" quat="0.940975 -0.330027 0.0351147 -0.0664435" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0569037 0.0178468 0.001" pos="0.473429 -0.532238 0.6907" quat="0.942098 0.269331 0.171995 -0.101635" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0998871 0.0324165 0.001" pos="-0.246924 -0.902706 0.8221" quat="0.702642 0.18395 0.0431744 -0.685997" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0623956 0.020131 0.001" pos="0.244075 -0.612077 0.478482" quat="0.844297 -0.294615 0.314521 0.318499" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0994692 0.0418083 0.001" pos="0.536906 -0.60915 0.581405" quat="0.849966 0.238647 0.469371 0.0172024" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0618323 0.0258811 0.001" pos="-0.26999 -0.634419 0.854615" quat="0.512321 -0.483494 -0.284344 -0.650314" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0426912 0.015 0.001" pos="0.0522054 -0.562791 0.729089" quat="0.62347 -0.274076 -0.183168 -0.708955" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.100773 0.0426646 0.001" pos="-0.0918428 -0.399139 0.796961" quat="0.224254 -0.27508 -0.475869 -0.804729" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0458424 0.0169262 0.001" pos="-0.276803 -0.802544 0.822584" quat="0.648456 -0.316803 -0.414117 -0.55466" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112857 0.0430249 0.001" pos="0.00278624 -0.397954 0.732028" quat="0.921325 -0.00300795 -0.388139 -0.0223282" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.076619 0.0332869 0.001" pos="0.218178 -0.639184 0.635575" quat="0.811992 -0.1259 -0.569897 -0.00597677" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108338 0.0338106 0.001" pos="0.209058 -0.442243 0.669308" quat="0.857731 0.218565 0.203578 0.41843" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0612574 0.027132 0.001" pos="0.208875 -0.665309 0.680557" quat="-0.201423 0.627012 0.25849 0.70673" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0932894 0.0408679 0.001" pos="0.221341 -0.554998 0.626553" quat="0.964369 -0.171908 0.200304 -0.0178213" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107165 0.0406103 0.001" pos="-0.366789 -0.612512 0.759543" quat="0.414283 -0.0660582 0.0904839 0.903227" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0909325 0.0379252 0.001" pos="-0.187166 -0.612654 0.830169" quat="0.802575 0.106033 -0.27751 0.517319" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0987551 0.0360095 0.001" pos="-0.333126 -0.479571 0.874315" quat="0.62701 0.341768 0.0986677 0.693049" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.12065 0.05 0.001" pos="0.291885 -0.560229 0.574251" quat="0.859382 0.214962 0.220413 0.408254" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.04761 0.0151199 0.001" pos="-0.355568 -0.778498 0.811221" quat="0.228411 0.202267 -0.23453 0.922991" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.118235 0.0437548 0.001" pos="0.0441173 -0.381179 0.688604" quat="0.681288 0.0314592 0.126389 0.720335" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0675208 0.0234261 0.001" pos="0.424731 -0.373847 0.723518" quat="0.668765 -0.0573387 0.0293444 0.740678" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0685105 0.0266522 0.001" pos="0.121151 -0.762997 0.588656" quat="0.433257 0.00670282 -0.11629 -0.893712" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0945807 0.0336874 0.001" pos="-0.0767939 -0.467337 0.721854" quat="0.70644 -0.22307 -0.3233 -0.588778" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.105032 0.0446924 0.001" pos="-0.0922774 -0.288519 0.458967" quat="0.691724 -0.287225 0.337258 0.570331" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106224 0.0325533 0.001" pos="0.541344 -0.61241 0.76073" quat="0.850628 0.313017 -0.347356 0.240409" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.09044 0.0405033 0.001" pos="-0.296944 -0.721263 0.90932" quat="0.283499 0.419021 0.0761125 0.859218" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.108425 0.0440779 0.001" pos="0.0609128 -0.271863 0.817117" quat="0.729116 -0.0613494 -0.131053 0.668918" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0488411 0.0195862 0.001" pos="0.0910171 -0.578851 0.685081" quat="0.774689 -0.266894 -0.26031 -0.510747" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0419718 0.015 0.001" pos="0.487896 -0.636126 0.768278" quat="0.92884 -0.321211 0.183273 0.0221626" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0575453 0.0253748 0.001" pos="-0.349905 -0.672012 0.754086" quat="0.274121 -0.194272 0.19322 0.921836" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.111616 0.0482304 0.001" pos="-0.332082 -0.858075 0.679105" quat="0.267312 0.514049 -0.140737 -0.802802" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.114523 0.044273 0.001" pos="0.136479 -0.489012 0.801203" quat="0.854093 0.34216 -0.175365 -0.350284" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0722194 0.024642 0.001" pos="0.468597 -0.530123 0.700831" quat="0.923914 0.270396 -0.131933 -0.236354" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0728664 0.0224982 0.001" pos="0.241169 -0.746724 0.589895" quat="0.849214 -0.0430568 0.0442021 -0.524431" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0668489 0.0266227 0.001" pos="0.208374 -0.533315 0.573584" quat="0.727596 -0.0857521 -0.121744 0.669648" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0831746 0.0257591 0.001" pos="0.365673 -0.492068 0.80351" quat="0.422363 0.300157 -0.457201 0.722829" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.103237 0.0433454 0.001" pos="0.465394 -0.636396 0.779235" quat="0.785634 -0.0975086 -0.0561879 -0.60837" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0513835 0.0208207 0.001" pos="0.245857 -0.719817 0.663889" quat="0.694308 -0.218767 -0.255267 -0.63633" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.108987 0.0363913 0.001" pos="0.297821 -0.578092 0.570401" quat="0.899364 0.043033 0.180137 0.396034" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0791344 0.0286734 0.001" pos="0.404118 -0.577571 0.82837" quat="0.290338 -0.484426 0.0888321 -0.820454" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.107169 0.0435789 0.001" pos="0.100812 -0.789192 0.64535" quat="0.280673 -0.299384 0.185059 -0.892942" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.106047 0.0328103 0.001" pos="0.164125 -0.395207 0.76426" quat="0.932107 0.341468 0.11446 -0.0384139" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0690629 0.0266305 0.001" pos="0.0529119 -0.414428 0.616366" quat="0.865405 -0.484063 0.0323115 -0.125355" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0876073 0.0277794 0.001" pos="0.324551 -0.621401 0.576589" quat="0.903381 -0.233021 0.192173 0.304425" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0756824 0.0318737 0.001" pos="-0.388299 -0.530448 0.787522" quat="0.329393 -0.300087 -0.0505148 0.89381" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0751983 0.033026 0.001" pos="0.520145 -0.507601 0.724764" quat="0.96792 -0.131806 0.176084 0.121463" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0457576 0.0175453 0.001" pos="0.187006 -0.737677 0.563437" quat="0.557187 -0.03076 0.152861 -0.815617" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.118852 0.0371956 0.001" pos="0.146145 -0.661019 0.746463" quat="0.719622 0.141632 -0.419992 -0.534502" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0912331 0.0342584 0.001" pos="-0.0871464 -0.366802 0.711573" quat="0.0694115 0.408095 -0.00992787 0.910243" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0551086 0.020062 0.001" pos="-0.130818 -0.340604 0.623062" quat="0.381386 -0.213443 -0.125351 0.890659" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119859 0.05 0.001" pos="0.348286 -0.610343 0.530359" quat="0.968234 -0.0281008 0.248145 -0.0125384" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0842161 0.0282793 0.001" pos="0.0118348 -0.401532 0.831128" quat="0.713313 -0.278089 -0.490481 -0.416269" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0623924 0.0245902 0.001" pos="0.445692 -0.568047 0.835788" quat="0.709863 0.20045 -0.1955 0.646292" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0690027 0.0208816 0.001" pos="0.514733 -0.723671 0.666606" quat="0.766533 0.219442 -0.11463 -0.592564" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.044616 0.015 0.001" pos="0.082297 -0.366073 0.748648" quat="0.955233 0.257768 0.13204 0.0604275" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0737494 0.026429 0.001" pos="-0.373134 -0.511104 0.805756" quat="0.533459 0.0526343 0.378051 0.754804" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0723981 0.0265261 0.001" pos="0.409532 -0.601243 0.770649" quat="0.678282 -0.0870467 -0.270218 -0.677745" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0504976 0.0186736 0.001" pos="-0.200508 -0.752077 0.789194" quat="0.777455 0.121231 -0.332928 -0.51964" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0596397 0.0267224 0.001" pos="-0.105316 -0.402675 0.67578" quat="0.804831 -0.195523 -0.50269 -0.24763" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0482852 0.0189372 0.001" pos="0.0514329 -0.394647 0.73669" quat="0.96443 -0.132142 -0.228658 0.0113621" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.091571 0.0367012 0.001" pos="-0.320968 -0.62273 0.730312" quat="0.40234 -0.0589696 0.161679 0.899169" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0882027 0.0273657 0.001" pos="-0.080354 -0.304001 0.631037" quat="0.654555 0.433387 -0.18635 0.590768" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0981797 0.0297616 0.001" pos="0.497468 -0.716064 0.599548" quat="0.806889 0.061535 0.354096 -0.468786" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0983589 0.0349621 0.001" pos="-0.1367 -0.305415 0.487776" quat="0.526264 -0.351576 0.122721 0.764448" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.100881 0.0358546 0.001" pos="-0.289126 -0.607205 0.927092" quat="0.72803 -0.0666554 -0.641785 -0.231605" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0789115 0.0266742 0.001" pos="0.246728 -0.790984 0.551805" quat="0.878876 0.0696698 0.325267 -0.341943" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.076826 0.0314553 0.001" pos="0.140375 -0.786359 0.561179" quat="0.543727 0.0312816 0.213888 -0.810946" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115258 0.0479057 0.001" pos="-0.209227 -0.362632 0.610935" quat="0.146632 -0.0719229 0.282035 0.945401" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0887329 0.0391564 0.001" pos="0.12969 -0.445964 0.722115" quat="0.635799 0.269121 0.0168114 0.723223" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.117751 0.0362445 0.001" pos="-0.229885 -0.534531 0.880336" quat="0.594926 0.490689 -0.175521 0.611947" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0886813 0.0379094 0.001" pos="0.0693841 -0.462771 0.685211" quat="0.614171 -0.116976 -0.54263 0.560949" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0509487 0.0207038 0.001" pos="-0.32428 -0.846826 0.736315" quat="0.596752 0.167795 0.409057 -0.66963" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.114282 0.042118 0.001" pos="0.497505 -0.527524 0.766251" quat="0.900491 0.122047 0.0205702 0.416889" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0767666 0.0328757 0.001" pos="-0.196081 -0.858176 0.840749" quat="0.755673 0.452567 -0.241205 -0.407384" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0671267 0.0211434 0.001" pos="0.0874658 -0.438674 0.707207" quat="0.834348 0.0966489 0.0411625 0.541136" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0828562 0.0358993 0.001" pos="0.151099 -0.808304 0.566285" quat="0.421131 0.377562 -0.295723 -0.769833" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0649298 0.0232792 0.001" pos="-0.0473671 -0.221788 0.616502" quat="0.538242 -0.211681 0.315835 0.752154" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0545109 0.0227447 0.001" pos="0.384637 -0.484824 0.582387" quat="0.767842 -0.303276 0.295572 0.480707" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0840366 0.0317483 0.001" pos="-0.0725931 -0.342875 0.66772" quat="0.871471 0.141701 -0.3314 0.332617" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.108357 0.04036 0.001" pos="0.512442 -0.41075 0.656401" quat="0.929976 0.0127046 0.289394 0.226351" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.111253 0.0474863 0.001" pos="-0.282584 -0.453345 0.847723" quat="0.761942 -0.027648 -0.163638 0.626022" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.120001 0.0391661 0.001" pos="0.368275 -0.408705 0.75091" quat="0.629909 0.230348 -0.122016 0.731619" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0418121 0.018321 0.001" pos="-0.303826 -0.774989 0.875872" quat="0.232243 0.031234 -0.568718 0.788446" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0503101 0.0205169 0.001" pos="-0.317353 -0.577672 0.747384" quat="0.249507 -0.28693 0.0990602 0.919568" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0911018 0.0305495 0.001" pos="0.295889 -0.537313 0.546907" quat="0.900057 0.00563057 0.254371 0.353782" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.123454 0.05 0.001" pos="-0.387455 -0.496265 0.74436" quat="0.230637 -0.37487 -0.225439 0.86917" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0663788 0.0266654 0.001" pos="0.171737 -0.750415 0.68719" quat="0.0569333 -0.596644 0.0433869 -0.799307" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0783484 0.03265 0.001" pos="0.293764 -0.701235 0.526159" quat="0.763172 -0.500144 0.383928 0.141505" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.122664 0.0439297 0.001" pos="-0.354098 -0.743363 0.873028" quat="0.150185 0.424942 -0.102364 0.886787" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.121742 0.0435678 0.001" pos="-0.275778 -0.829733 0.837357" quat="0.615899 -0.0886372 0.0114289 -0.782739" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.05661 0.0245199 0.001" pos="0.104237 -0.543466 0.752331" quat="0.0912094 -0.49803 -0.13202 -0.852184" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0682183 0.0303569 0.001" pos="-0.311382 -0.740462 0.800902" quat="0.0491788 0.035132 -0.0445433 0.997178" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0601759 0.0183197 0.001" pos="0.0467129 -0.285207 0.752412" quat="0.916129 0.0818098 0.17501 0.351264" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0673106 0.0229524 0.001" pos="0.00510445 -0.334614 0.823178" quat="0.465159 0.241905 -0.0570274 0.849622" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.115541 0.0465729 0.001" pos="0.276585 -0.78797 0.502148" quat="0.758393 0.0513733 0.114032 -0.639685" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.117176 0.0469815 0.001" pos="0.0337568 -0.255437 0.718458" quat="0.660882 -0.338208 -0.147112 0.653612" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0529504 0.0179329 0.001" pos="0.473023 -0.640676 0.730907" quat="0.884385 0.40992 0.12053 -0.187889" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0818985 0.026773 0.001" pos="0.48066 -0.585457 0.607291" quat="0.896687 0.021841 0.155927 -0.413717" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.124021 0.041329 0.001" pos="0.293677 -0.493337 0.544753" quat="0.808386 -0.287951 0.0322445 0.512403" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.112479 0.0431621 0.001" pos="-0.144182 -0.71568 0.885628" quat="0.903087 -0.175679 -0.359727 -0.155459" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.120386 0.0482149 0.001" pos="0.291434 -0.769389 0.510784" quat="0.865161 -0.0587012 0.362032 -0.342027" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0920827 0.0295351 0.001" pos="0.163296 -0.639015 0.668416" quat="0.814668 0.261062 -0.214679 -0.471249" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0520194 0.0213853 0.001" pos="0.0483046 -0.390667 0.6305" quat="0.954252 0.288196 -0.0162368 -0.0779923" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0776935 0.0310745 0.001" pos="0.430657 -0.437696 0.769229" quat="0.703559 0.213983 -0.0285819 0.677052" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.101407 0.0315119 0.001" pos="0.255298 -0.711536 0.437797" quat="0.319146 0.718064 -0.0870484 -0.612334" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0663305 0.0223451 0.001" pos="0.0730475 -0.318783 0.731975" quat="0.891153 -0.0501425 0.176633 0.414889" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0927095 0.0341759 0.001" pos="0.518156 -0.577413 0.756835" quat="0.937165 -0.229779 0.025769 0.261264" material="leaf"/>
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
    <body name="avocado" pos="-0.0168052 -0.370397 0.552571" quat="0.996874 -0.0210782 0.0761417 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202129 0.0202129 0.031622" pos="0 0 -0.000657807" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019684 0.019684 0.0314147" pos="0 0 0.000865061" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0302798 -0.00104986 0.00115099 0.0608467" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00104986 0.00115099 0.0608467 -0.00419942 0.00460394 0.0914136" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00419942 0.00460394 0.0914136 -0.0094487 0.0103589 0.121981" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00181522 -0.00352235 0.566057" xyaxes="-0.998714 0.0506889 0 -0.00185958 -0.0366391 0.999327" fovy="69.4"/>
  </worldbody>
</mujoco>
