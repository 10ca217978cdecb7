<mujoco model="hard-v2-289">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.258647" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.258647 0.120337 -0.443515 0.517192" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.120337 -0.443515 0.517192 0.227516 -0.447632 0.716491" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.227516 -0.447632 0.716491 0.239858 -0.436103 0.858916" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.227516 -0.447632 0.716491 0.368911 -0.45973 0.812748" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.120337 -0.443515 0.517192 0.139259 -0.440084 0.725908" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.139259 -0.440084 0.725908 0.0887442 -0.401719 0.858762" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.139259 -0.440084 0.725908 0.187664 -0.457818 0.855944" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.139259 -0.440084 0.725908 0.201628 -0.390885 0.825166" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.258647 0.024139 -0.411882 0.440466" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.024139 -0.411882 0.440466 0.000997044 -0.381286 0.594944" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.000997044 -0.381286 0.594944 0.0351003 -0.37048 0.688271" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.000997044 -0.381286 0.594944 -0.0529898 -0.314657 0.665373" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.024139 -0.411882 0.440466 -0.0087657 -0.323142 0.525889" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0087657 -0.323142 0.525889 -0.0576184 -0.281835 0.596303" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0087657 -0.323142 0.525889 -0.0323722 -0.271706 0.538544" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0087657 -0.323142 0.525889 0.00622784 -0.272382 0.557212" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.024139 -0.411882 0.440466 0.105653 -0.369322 0.540375" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.105653 -0.369322 0.540375 0.134322 -0.368117 0.631294" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.105653 -0.369322 0.540375 0.184791 -0.355626 0.593158" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.258647 -0.120633 -0.542167 0.488348" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.120633 -0.542167 0.488348 -0.253065 -0.486229 0.591364" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.253065 -0.486229 0.591364 -0.349728 -0.500709 0.675338" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.253065 -0.486229 0.591364 -0.305049 -0.448411 0.680251" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.253065 -0.486229 0.591364 -0.361056 -0.432224 0.620697" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.120633 -0.542167 0.488348 -0.22335 -0.457971 0.611495" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.22335 -0.457971 0.611495 -0.290884 -0.447447 0.707216" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.22335 -0.457971 0.611495 -0.243956 -0.401565 0.713782" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.22335 -0.457971 0.611495 -0.338567 -0.406851 0.666445" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.258647 -0.00631443 -0.591132 0.384486" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.00631443 -0.591132 0.384486 -0.109232 -0.636599 0.434275" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.109232 -0.636599 0.434275 -0.151056 -0.700313 0.473294" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.109232 -0.636599 0.434275 -0.180374 -0.684054 0.424002" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.00631443 -0.591132 0.384486 0.0394555 -0.658153 0.433901" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0394555 -0.658153 0.433901 0.0626458 -0.691407 0.480342" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0394555 -0.658153 0.433901 0.0713939 -0.691115 0.477284" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0394555 -0.658153 0.433901 0.0765206 -0.694935 0.489083" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.00631443 -0.591132 0.384486 -0.0305713 -0.588036 0.483947" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0305713 -0.588036 0.483947 -0.0711817 -0.609287 0.529389" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0305713 -0.588036 0.483947 -0.0225233 -0.578416 0.547236" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0305713 -0.588036 0.483947 -0.0494188 -0.617682 0.536621" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.258647 0.063895 -0.558408 0.447877" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.063895 -0.558408 0.447877 0.075166 -0.528372 0.567587" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.075166 -0.528372 0.567587 0.0666193 -0.535536 0.647533" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.075166 -0.528372 0.567587 0.122817 -0.529351 0.634783" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.075166 -0.528372 0.567587 0.106401 -0.529674 0.648493" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.063895 -0.558408 0.447877 0.0957435 -0.537309 0.597127" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0957435 -0.537309 0.597127 0.114073 -0.479856 0.681519" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0957435 -0.537309 0.597127 0.167096 -0.501909 0.674727" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0957435 -0.537309 0.597127 0.0787639 -0.529849 0.691858" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.021425 -0.374813 0.650847 0.00192159 -0.344583 0.654474" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0676607 0.0206773 0.001" pos="-0.358171 -0.333933 0.632807" quat="0.601768 -0.138907 0.160384 0.769972" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0643411 0.0243719 0.001" pos="-0.372467 -0.475729 0.59836" quat="0.0469457 -0.277706 -0.261172 0.92329" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0616615 0.0256408 0.001" pos="-0.09963 -0.264746 0.574162" quat="0.172913 0.173997 -0.530804 0.811218" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0826946 0.0288215 0.001" pos="-0.409462 -0.40449 0.540498" quat="0.0179383 -0.501934 -0.253251 0.826804" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0745986 0.0309413 0.001" pos="0.12735 -0.613335 0.64056" quat="0.749381 0.314216 -0.300365 -0.499477" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.121827 0.042691 0.001" pos="0.164941 -0.590504 0.724587" quat="0.670313 -0.528118 -0.127328 -0.505529" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0582088 0.0187513 0.001" pos="0.089111 -0.419573 0.693949" quat="0.931118 0.0435983 -0.0583783 -0.357366" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0834891 0.0371486 0.001" pos="0.223021 -0.266743 0.574763" quat="0.783026 -0.284516 -0.0796175 0.547341" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.117053 0.0385359 0.001" pos="-0.270452 -0.473573 0.758637" quat="0.760882 0.169419 -0.583759 0.227114" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0669814 0.0294574 0.001" pos="0.116751 -0.443109 0.629187" quat="0.627147 0.28574 0.261683 0.675693" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0609507 0.0241027 0.001" pos="0.105521 -0.465828 0.839576" quat="0.0482137 -0.32443 0.192614 -0.924835" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0720762 0.0260862 0.001" pos="0.39719 -0.5419 0.818287" quat="0.391609 -0.713461 0.489406 -0.313206" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0629633 0.0256214 0.001" pos="-0.121691 -0.553024 0.545192" quat="0.4073 0.0363595 -0.193533 0.891813" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0958204 0.0393662 0.001" pos="0.15241 -0.371776 0.795084" quat="0.269929 0.262107 0.354377 0.85607" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0547381 0.0181988 0.001" pos="0.217237 -0.397075 0.873241" quat="0.825627 -0.174274 -0.250393 0.474629" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0616549 0.0260673 0.001" pos="-0.248788 -0.434004 0.769852" quat="0.879433 -0.0343485 -0.467746 0.0814331" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117606 0.05 0.001" pos="0.0872355 -0.269129 0.857305" quat="0.702237 0.0342756 0.0424701 0.709848" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.117162 0.0466942 0.001" pos="0.313327 -0.333098 0.748475" quat="0.842156 0.136842 0.0191768 0.52123" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.101312 0.0380323 0.001" pos="-0.359584 -0.397952 0.725847" quat="-0.00077603 0.0542144 0.300092 0.952368" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0683338 0.0301626 0.001" pos="-0.342406 -0.459204 0.714172" quat="0.11485 -0.507689 0.254275 -0.815111" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0621741 0.0225169 0.001" pos="0.0755669 -0.466753 0.898166" quat="0.598835 -0.236692 -0.128186 -0.754282" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.119117 0.048357 0.001" pos="-0.421626 -0.522081 0.663154" quat="0.277736 -0.210848 -0.00765132 -0.937202" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0726149 0.0302453 0.001" pos="0.202682 -0.358925 0.877149" quat="0.456109 0.282613 0.266438 0.80069" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0918135 0.0407199 0.001" pos="0.136466 -0.610905 0.721573" quat="0.823931 0.28037 -0.366366 -0.329101" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0649667 0.0285459 0.001" pos="0.0213073 -0.717962 0.529425" quat="0.23266 -0.396903 -0.0326083 -0.887285" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0920079 0.0334657 0.001" pos="0.172534 -0.358074 0.783908" quat="0.474947 0.00986123 -0.222269 0.851425" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.100016 0.0325115 0.001" pos="-0.314119 -0.399353 0.69271" quat="0.600085 0.24047 -0.170794 0.743573" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106342 0.0335328 0.001" pos="-0.134916 -0.571816 0.592213" quat="-0.0250246 0.190927 0.267471 0.944129" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0525263 0.0216414 0.001" pos="0.360825 -0.512791 0.844955" quat="0.724724 0.0509565 -0.448067 -0.520975" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0790312 0.0295661 0.001" pos="0.0820898 -0.531036 0.747923" quat="0.435885 -0.391856 -0.265782 -0.765384" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0458981 0.0182008 0.001" pos="-0.362618 -0.372319 0.631536" quat="0.65373 0.244568 0.127496 0.704676" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0805853 0.0294697 0.001" pos="0.137141 -0.535547 0.849936" quat="0.479616 -0.277182 0.14123 -0.820483" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.111599 0.0437877 0.001" pos="0.0674762 -0.640341 0.689907" quat="0.562149 -0.207297 -0.05501 -0.798743" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.115589 0.0425421 0.001" pos="0.306611 -0.459118 0.811907" quat="0.966921 0.247223 0.0527824 -0.0340403" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0876638 0.0330413 0.001" pos="-0.366949 -0.330013 0.608216" quat="0.523996 -0.244065 0.141761 0.803595" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0647964 0.0277052 0.001" pos="0.110554 -0.346593 0.678095" quat="0.923432 -0.346504 0.0072168 0.164791" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.117249 0.0371759 0.001" pos="-0.145835 -0.709553 0.600521" quat="0.413383 -0.576531 -0.338962 -0.617926" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0886005 0.0393537 0.001" pos="-0.0326487 -0.714799 0.511076" quat="0.73709 0.162019 -0.0200425 -0.655779" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.093972 0.0353442 0.001" pos="-0.369997 -0.378135 0.678721" quat="0.338438 -0.149876 -0.0249293 0.928642" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.122621 0.0453493 0.001" pos="0.120352 -0.278153 0.633904" quat="0.935108 -0.20052 -0.280278 -0.0825235" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0989426 0.0430456 0.001" pos="-0.155005 -0.533398 0.543442" quat="0.359174 0.0562462 -0.0258568 0.931215" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113495 0.0386351 0.001" pos="0.199853 -0.543354 0.747489" quat="0.897816 0.185892 -0.357702 -0.177259" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.112548 0.0362636 0.001" pos="0.217954 -0.461071 0.646408" quat="0.71514 -0.399404 -0.00976159 -0.573547" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106992 0.043517 0.001" pos="0.186944 -0.405561 0.925201" quat="0.87509 -0.344545 -0.315416 -0.126567" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0414121 0.015 0.001" pos="-0.046427 -0.662186 0.504535" quat="0.682723 -0.066951 0.254479 -0.681651" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0704003 0.023697 0.001" pos="-0.351479 -0.57611 0.644956" quat="0.56822 -0.00893781 0.0709353 -0.819765" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0820421 0.0290098 0.001" pos="-0.346881 -0.320023 0.632668" quat="0.640886 0.0086328 0.246842 0.726815" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.115636 0.0413678 0.001" pos="0.192194 -0.435066 0.56416" quat="0.88494 -0.00294954 0.246993 0.394799" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0594664 0.0266832 0.001" pos="-0.123428 -0.335945 0.668175" quat="0.129424 -0.0460754 0.122125 -0.982961" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0419594 0.0167949 0.001" pos="0.292689 -0.4545 0.869636" quat="0.980025 0.0574799 -0.105323 -0.158599" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.116976 0.0474803 0.001" pos="-0.392118 -0.403493 0.597827" quat="0.211617 -0.216972 -0.125425 0.944675" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0907868 0.0284702 0.001" pos="0.090523 -0.635536 0.646734" quat="0.759792 0.160371 -0.240759 -0.582264" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101177 0.034433 0.001" pos="0.0144594 -0.345332 0.737782" quat="0.79164 0.204742 -0.551352 0.16552" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.123086 0.05 0.001" pos="0.263243 -0.454746 0.593633" quat="0.856132 -0.395247 0.154788 0.294717" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.11762 0.05 0.001" pos="-0.159107 -0.292567 0.596518" quat="0.191891 -0.172672 0.300268 0.91826" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.119428 0.0492608 0.001" pos="-0.00715374 -0.764049 0.568409" quat="0.292851 -0.320958 -0.0206503 -0.900443" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0841773 0.0309166 0.001" pos="0.0651147 -0.624644 0.697599" quat="0.613442 -0.182274 -0.0158387 -0.768254" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.103811 0.0348696 0.001" pos="-0.145186 -0.41708 0.771065" quat="0.834813 -0.457183 -0.24713 -0.181653" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.11949 0.0488034 0.001" pos="0.254682 -0.381553 0.580488" quat="0.989862 0.129517 0.0266124 -0.0518597" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0475136 0.0170267 0.001" pos="-0.132774 -0.755748 0.450916" quat="0.7311 0.334235 -0.0268313 -0.594188" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0672137 0.0258357 0.001" pos="0.22581 -0.356432 0.873554" quat="0.642222 0.0459749 -0.0841703 0.760495" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0996953 0.0304143 0.001" pos="-0.0308532 -0.504162 0.686813" quat="0.117604 -0.0155527 -0.319916 0.93999" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.098482 0.0423648 0.001" pos="0.105256 -0.510696 0.91169" quat="0.350272 -0.136609 -0.411468 -0.830266" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0912751 0.0364478 0.001" pos="-0.248622 -0.711327 0.432625" quat="-0.00154461 0.202415 -0.263194 -0.943268" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0636965 0.0246047 0.001" pos="0.184541 -0.42849 0.636417" quat="0.877387 -0.221951 0.0690751 -0.419712" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109316 0.0329589 0.001" pos="0.364288 -0.379171 0.896976" quat="0.629235 0.387307 -0.21514 0.63857" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0731962 0.0289112 0.001" pos="-0.347498 -0.366256 0.576016" quat="0.535416 -0.380387 -0.128596 0.743033" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.122406 0.0424818 0.001" pos="-0.435315 -0.490672 0.669058" quat="0.15107 0.0562154 -0.0959049 -0.982253" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0954464 0.041562 0.001" pos="-0.404147 -0.4162 0.721121" quat="0.295727 0.46634 -0.329963 0.765635" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0843648 0.0256904 0.001" pos="0.117487 -0.537264 0.761421" quat="0.708351 0.133119 -0.634869 -0.278316" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0824893 0.0319007 0.001" pos="0.0652624 -0.503777 0.704063" quat="0.414305 0.265725 -0.554941 0.670658" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117515 0.040184 0.001" pos="0.119258 -0.558997 0.907359" quat="0.390055 -0.299583 0.159994 -0.855867" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.11796 0.0438077 0.001" pos="0.205855 -0.345867 0.858389" quat="0.794784 0.474277 -0.0516162 0.37512" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0825829 0.0274918 0.001" pos="-0.211025 -0.319138 0.681292" quat="0.799519 0.110593 0.178819 0.562639" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.113661 0.0422684 0.001" pos="0.252374 -0.558773 0.880598" quat="0.732457 -0.136658 -0.0947472 -0.660192" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0966488 0.0321689 0.001" pos="-0.300865 -0.553031 0.678217" quat="0.540543 0.0818754 -0.288918 -0.785898" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0618462 0.0209815 0.001" pos="0.226849 -0.447407 0.869481" quat="0.663059 -0.480843 -0.0358377 -0.572589" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0556491 0.0225998 0.001" pos="-0.38268 -0.410011 0.684182" quat="0.315194 0.49761 -0.182687 0.787186" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0514187 0.022043 0.001" pos="-0.0769705 -0.28709 0.569128" quat="-0.0128372 0.291067 0.237212 0.926739" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0994705 0.0363541 0.001" pos="0.243674 -0.347033 0.614613" quat="0.943649 -0.315864 0.00181291 0.0987585" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.108042 0.0371768 0.001" pos="-0.168435 -0.595381 0.539613" quat="0.05217 0.06759 0.439574 0.894139" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.121589 0.05 0.001" pos="-0.0099832 -0.31458 0.718319" quat="0.635163 -0.513276 -0.348305 -0.460216" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0839672 0.0302847 0.001" pos="-0.162282 -0.600507 0.49173" quat="-0.0108048 -0.199073 -0.273901 0.940867" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.106971 0.0402845 0.001" pos="-0.234714 -0.705876 0.394218" quat="0.209811 0.221467 0.30995 -0.900479" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0631647 0.0228219 0.001" pos="0.0708332 -0.245722 0.525597" quat="0.959273 -0.0197471 0.190581 0.20757" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0449754 0.019798 0.001" pos="-0.365233 -0.419543 0.670695" quat="0.350662 0.476443 -0.226639 0.77374" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0872756 0.036528 0.001" pos="0.163528 -0.570259 0.725487" quat="0.907728 -0.282797 -0.163261 -0.263442" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.112651 0.0402318 0.001" pos="-0.364175 -0.39169 0.689534" quat="0.0905114 0.0271187 0.232598 0.967972" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.068185 0.0227149 0.001" pos="-0.40103 -0.490401 0.638609" quat="0.302896 -0.132668 -0.0783645 -0.940485" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124798 0.05 0.001" pos="-0.0171615 -0.151032 0.59213" quat="0.787894 0.0714221 0.0398407 0.610356" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124464 0.0412322 0.001" pos="0.439563 -0.339856 0.812667" quat="0.861929 -0.113962 -0.0664532 0.489566" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0743451 0.0245458 0.001" pos="-0.0498562 -0.335571 0.752179" quat="0.704995 -0.143244 -0.629359 -0.29389" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0402651 0.0154635 0.001" pos="0.0741899 -0.568554 0.665013" quat="0.458848 -0.188104 -0.189105 -0.847535" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.042566 0.0157801 0.001" pos="0.108965 -0.441977 0.892223" quat="0.58225 -0.566324 -0.0035823 -0.583309" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0686493 0.0282092 0.001" pos="0.268789 -0.513165 0.83082" quat="0.836577 -0.00209747 -0.169532 -0.520954" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.121044 0.0437201 0.001" pos="0.111876 -0.353573 0.880009" quat="0.432662 0.327093 -0.0210723 0.839863" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109563 0.0408319 0.001" pos="-0.306197 -0.533924 0.770817" quat="0.703833 0.00364871 -0.519019 -0.485" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0499109 0.0163758 0.001" pos="-0.353603 -0.374286 0.605924" quat="0.654598 -0.199374 -0.0837802 0.724384" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0736552 0.0309957 0.001" pos="0.361296 -0.478985 0.898951" quat="0.199182 -0.64605 -0.0583754 -0.734533" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0565463 0.0246467 0.001" pos="0.0815363 -0.603502 0.647531" quat="0.731205 -0.245219 0.090398 -0.630107" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.117156 0.0469614 0.001" pos="-0.274259 -0.630068 0.456201" quat="0.129839 0.104037 -0.0180347 0.985897" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106922 0.0398751 0.001" pos="0.26615 -0.486279 0.789064" quat="0.935118 -0.182205 -0.0261206 -0.302776" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0660469 0.0276613 0.001" pos="0.266433 -0.434104 0.824884" quat="0.406706 0.556001 -0.293777 0.662682" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.119215 0.0369081 0.001" pos="0.0193536 -0.211066 0.649907" quat="0.841364 0.097987 0.0494668 0.529204" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.104271 0.0461997 0.001" pos="-0.0238083 -0.733821 0.550715" quat="0.0394445 -0.368805 0.392068 -0.841849" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0609293 0.0189036 0.001" pos="-0.0995717 -0.284183 0.542851" quat="0.0473753 0.0461669 -0.261257 0.963" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0859774 0.032447 0.001" pos="0.2111 -0.405042 0.509234" quat="0.856124 0.393943 0.146047 -0.300885" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0787681 0.0245098 0.001" pos="-0.346009 -0.504658 0.663266" quat="0.288195 0.132751 -0.137294 -0.938334" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.082545 0.0371278 0.001" pos="-0.0961472 -0.774982 0.503702" quat="0.853743 -0.22929 -0.057985 -0.463881" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0580713 0.0239513 0.001" pos="-0.342797 -0.3943 0.735567" quat="0.417596 0.517497 -0.34418 0.662836" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.111056 0.04077 0.001" pos="-0.387157 -0.391471 0.730077" quat="0.417324 0.429242 -0.300815 0.742363" material="leaf"/>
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
    <body name="avocado" pos="-0.0217427 -0.376352 0.539972" quat="0.995565 -0.0899012 0.0277061 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185073 0.0185073 0.0236098" pos="0 0 -0.00218262" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016496 0.016496 0.0229222" pos="0 0 0.00287029" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0237924 0.00190589 0.00118245 0.0556841" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00190589 0.00118245 0.0556841 0.00762356 0.00472978 0.0875757" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00762356 0.00472978 0.0875757 0.017153 0.010642 0.119467" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0361019 -0.0517574 0.565729" xyaxes="-0.999833 -0.0182646 0 0.00145201 -0.0794853 0.996835" fovy="69.4"/>
  </worldbody>
</mujoco>
