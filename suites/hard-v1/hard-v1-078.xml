<mujoco model="hard-v1-078">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250496" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250496 -0.015147 -0.601887 0.390611" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.015147 -0.601887 0.390611 -0.0515611 -0.569553 0.515611" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0515611 -0.569553 0.515611 -0.0372896 -0.558358 0.59881" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0515611 -0.569553 0.515611 -0.110489 -0.528837 0.583989" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0515611 -0.569553 0.515611 -0.120288 -0.537715 0.580119" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.015147 -0.601887 0.390611 -0.130052 -0.605645 0.461048" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.130052 -0.605645 0.461048 -0.174256 -0.603981 0.531189" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.130052 -0.605645 0.461048 -0.220005 -0.647561 0.49864" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.130052 -0.605645 0.461048 -0.218863 -0.571274 0.491775" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.250496 0.105198 -0.554479 0.473223" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.105198 -0.554479 0.473223 0.139025 -0.458513 0.633328" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.139025 -0.458513 0.633328 0.149723 -0.420755 0.778423" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.139025 -0.458513 0.633328 0.216552 -0.43447 0.731461" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.139025 -0.458513 0.633328 0.115412 -0.365449 0.723278" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.105198 -0.554479 0.473223 0.0996892 -0.595786 0.618886" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0996892 -0.595786 0.618886 0.155609 -0.602553 0.7086" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0996892 -0.595786 0.618886 0.136658 -0.62528 0.704577" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0996892 -0.595786 0.618886 0.140531 -0.643129 0.705914" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.105198 -0.554479 0.473223 0.124001 -0.567413 0.65184" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.124001 -0.567413 0.65184 0.152249 -0.512543 0.772291" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.124001 -0.567413 0.65184 0.202068 -0.55587 0.762556" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.124001 -0.567413 0.65184 0.167864 -0.594558 0.771929" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.250496 -0.0795511 -0.443252 0.518543" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0795511 -0.443252 0.518543 -0.0298262 -0.356307 0.719871" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0795511 -0.443252 0.518543 -0.084147 -0.326661 0.621007" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.003" fromto="-0.0307763 -0.357969 0.716024 0.00702099 -0.382128 0.717122" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105366 0.0338471 0.001" pos="0.208801 -0.702181 0.748079" quat="0.831289 0.0129097 0.0408877 -0.554184" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0977769 0.0411437 0.001" pos="0.166752 -0.452789 0.743471" quat="0.705439 0.058249 -0.139743 0.692412" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0617731 0.018848 0.001" pos="-0.221719 -0.709656 0.461684" quat="0.621601 0.118356 0.184549 -0.752028" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.103615 0.040353 0.001" pos="0.105245 -0.72246 0.639409" quat="0.492195 0.487687 -0.493053 -0.526122" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0705378 0.0211938 0.001" pos="0.139677 -0.307014 0.671064" quat="0.78522 -0.0340526 0.247162 0.566728" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0871981 0.0301234 0.001" pos="-0.0944621 -0.449439 0.624669" quat="0.764753 -0.203725 -0.406598 0.456428" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105485 0.0442583 0.001" pos="0.104566 -0.510811 0.818409" quat="0.373189 0.378949 0.00881576 0.846788" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0544333 0.0200523 0.001" pos="0.192937 -0.467237 0.806583" quat="0.892823 0.118578 -0.272115 -0.338762" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0866093 0.0303003 0.001" pos="0.142536 -0.697486 0.673647" quat="0.765618 0.0642442 -0.151554 -0.621878" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.074372 0.0320772 0.001" pos="0.165552 -0.296314 0.699943" quat="0.83571 0.281344 0.272397 0.385011" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.114211 0.0459671 0.001" pos="0.226472 -0.699269 0.634687" quat="0.935754 -0.0769828 0.205661 -0.275936" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0950514 0.0350288 0.001" pos="0.244688 -0.465487 0.744239" quat="0.965467 -0.0320139 0.0655646 0.250101" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.106476 0.0427985 0.001" pos="0.0625907 -0.284117 0.655255" quat="0.50572 -0.130325 0.27109 0.808562" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0408891 0.0151955 0.001" pos="0.0897069 -0.654819 0.715525" quat="0.0908159 -0.350569 0.359331 -0.860078" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.113929 0.0387495 0.001" pos="-0.230055 -0.525078 0.51368" quat="0.100894 -0.253242 0.182818 0.944599" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0714228 0.0261261 0.001" pos="-0.1294 -0.583575 0.646377" quat="0.602736 -0.125877 -0.492429 -0.615124" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0945286 0.0339812 0.001" pos="0.222483 -0.687956 0.693989" quat="0.851399 0.284827 -0.0685694 -0.435077" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0721734 0.0314379 0.001" pos="0.0102703 -0.300592 0.667826" quat="0.811809 -0.343664 -0.0654022 0.46753" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.078342 0.0243691 0.001" pos="-0.244534 -0.569405 0.509206" quat="0.288088 0.239397 0.220702 0.900547" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104536 0.0388897 0.001" pos="0.0725699 -0.614903 0.841166" quat="0.237015 -0.212654 -0.498485 -0.806297" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0516679 0.0209323 0.001" pos="0.163649 -0.626445 0.656525" quat="0.86103 -0.145734 0.148228 -0.464131" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0928738 0.0312892 0.001" pos="0.210983 -0.497067 0.823815" quat="0.882764 0.0683483 -0.267751 -0.379955" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0553655 0.0234899 0.001" pos="0.212114 -0.586284 0.666544" quat="0.975053 0.0309596 0.141197 -0.168455" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0605 0.0252959 0.001" pos="-0.147067 -0.550028 0.576467" quat="0.758636 0.323322 -0.16462 0.541142" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0639998 0.0230549 0.001" pos="0.00140114 -0.433288 0.701125" quat="0.872501 -0.158059 -0.199615 -0.417029" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0569379 0.0238285 0.001" pos="-0.0525094 -0.56451 0.60863" quat="0.740681 -0.304483 -0.516587 -0.303018" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0566072 0.0205147 0.001" pos="0.213966 -0.525584 0.732866" quat="0.97006 0.239293 -0.00197786 0.0414515" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.12495 0.05 0.001" pos="-0.276275 -0.538935 0.470262" quat="0.249789 -0.116773 0.0446775 0.960194" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0540091 0.0188817 0.001" pos="0.144807 -0.680872 0.665765" quat="0.785967 0.165423 -0.0213432 -0.595345" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0950642 0.0404933 0.001" pos="0.159331 -0.611824 0.847154" quat="0.41759 -0.362595 -0.223366 -0.802653" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0417976 0.015 0.001" pos="-0.198459 -0.53153 0.461698" quat="0.612655 -0.142547 0.0922115 0.771901" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0512682 0.0211554 0.001" pos="0.206188 -0.627908 0.678224" quat="0.957434 0.143464 0.112632 -0.223722" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0817234 0.0249505 0.001" pos="0.056548 -0.40654 0.726039" quat="0.202091 0.0792007 -0.218 0.951505" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0769441 0.0256177 0.001" pos="-0.245101 -0.628205 0.482902" quat="0.140129 0.134522 0.0620883 -0.978985" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0925421 0.0382747 0.001" pos="-0.0601879 -0.262062 0.687731" quat="0.620763 -0.0166555 0.0450086 0.782528" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.109898 0.0442506 0.001" pos="-0.213246 -0.557275 0.50688" quat="0.0992553 0.215493 0.225693 -0.944867" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0612479 0.0199348 0.001" pos="0.19336 -0.66488 0.676865" quat="0.94162 -0.093158 0.162807 -0.279582" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110469 0.0495283 0.001" pos="0.231232 -0.4924 0.798966" quat="0.806337 -0.339088 -0.32695 0.357693" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0488947 0.0190809 0.001" pos="0.149078 -0.573528 0.739932" quat="0.761434 0.131952 -0.263283 0.577486" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0842407 0.0321787 0.001" pos="0.000906089 -0.339696 0.652929" quat="0.961178 0.0135082 -0.270347 0.053548" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.121134 0.05 0.001" pos="0.342338 -0.457803 0.684922" quat="0.965276 0.173886 0.156026 -0.116888" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0439175 0.018538 0.001" pos="0.0188345 -0.3282 0.706072" quat="0.959966 -0.0338774 0.071478 0.268716" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.110366 0.0393911 0.001" pos="0.275614 -0.627556 0.725837" quat="0.957894 0.226508 0.039403 -0.171987" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.059381 0.0239642 0.001" pos="-0.00668883 -0.322268 0.640431" quat="0.665439 -0.563821 -0.211255 0.441212" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0474243 0.0188144 0.001" pos="-0.0850777 -0.589436 0.59262" quat="0.603172 -0.233049 -0.416847 -0.638835" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0686732 0.0264576 0.001" pos="0.248133 -0.501425 0.724705" quat="0.868945 0.307739 0.24505 0.300303" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0567639 0.0208175 0.001" pos="0.0996713 -0.591564 0.753964" quat="0.373621 0.339597 -0.247657 0.82689" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.121031 0.05 0.001" pos="0.121486 -0.718038 0.771873" quat="0.610218 -0.0470345 -0.325568 -0.720713" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0875461 0.0279433 0.001" pos="-0.218491 -0.551123 0.57865" quat="0.0602077 0.61647 0.158457 0.768916" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0795023 0.0270168 0.001" pos="0.182396 -0.647986 0.743506" quat="0.6078 -0.471763 0.183291 -0.611902" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.106958 0.0357676 0.001" pos="0.0456237 -0.469137 0.800756" quat="0.26968 0.0504841 -0.472213 0.837699" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0692877 0.0230157 0.001" pos="-0.0990529 -0.381198 0.671511" quat="-0.120876 -0.623791 0.334244 -0.6961" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0416403 0.0158634 0.001" pos="0.165875 -0.35499 0.736481" quat="0.960263 0.0457624 -0.196544 0.192799" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0584706 0.0211383 0.001" pos="-0.148953 -0.591348 0.621347" quat="0.42954 -0.347013 0.020134 -0.83347" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0680371 0.0212672 0.001" pos="0.205658 -0.621089 0.66159" quat="0.976631 0.19549 0.0730897 -0.0513238" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0468833 0.0162367 0.001" pos="0.152614 -0.524709 0.730981" quat="0.757249 -0.0836986 -0.358975 0.539171" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0524753 0.0167616 0.001" pos="0.172729 -0.496593 0.754063" quat="0.640079 0.208674 -0.0390759 0.738395" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0498215 0.0157231 0.001" pos="-0.125407 -0.626618 0.559553" quat="0.777082 -0.412628 -0.29216 -0.374866" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0588601 0.0241352 0.001" pos="-0.148632 -0.585763 0.528376" quat="0.194072 0.160819 -0.167834 -0.953051" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0753057 0.0331433 0.001" pos="0.24355 -0.552288 0.759857" quat="0.944752 -0.242473 -0.0759889 0.207066" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.101158 0.0315329 0.001" pos="0.214423 -0.703237 0.646037" quat="0.914655 0.141136 0.137774 -0.352854" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0629807 0.0262071 0.001" pos="0.185746 -0.669901 0.64923" quat="0.911581 0.221308 0.108317 -0.329105" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0696281 0.0248658 0.001" pos="-0.230997 -0.52368 0.560692" quat="0.535614 0.37607 -0.26229 0.70915" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.1142 0.0387364 0.001" pos="0.103742 -0.757716 0.673569" quat="0.628151 -0.0192314 0.0963209 -0.771867" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.116605 0.047562 0.001" pos="-0.142853 -0.384028 0.766194" quat="0.0900734 -0.303141 -0.102542 -0.943121" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.104615 0.0451124 0.001" pos="0.0758654 -0.402904 0.743245" quat="0.971497 0.0670615 -0.14005 -0.179117" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0734022 0.0275859 0.001" pos="0.110402 -0.569941 0.768319" quat="0.428457 0.409784 -0.0745649 0.801837" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0585106 0.0258334 0.001" pos="0.110591 -0.69231 0.708655" quat="0.567052 0.131545 -0.291077 -0.759224" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0589599 0.0199902 0.001" pos="0.242564 -0.468441 0.657068" quat="0.972361 -0.0989822 0.166709 -0.130097" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0924866 0.0393244 0.001" pos="0.0677425 -0.714742 0.727683" quat="0.424107 0.0507693 -0.439091 -0.790414" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0931893 0.0282399 0.001" pos="0.285351 -0.560861 0.699259" quat="0.935369 -0.306404 0.170918 0.0445897" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0726457 0.024491 0.001" pos="-0.116182 -0.564312 0.635837" quat="-0.0208458 -0.224908 0.23488 -0.945417" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0695126 0.021896 0.001" pos="0.0186816 -0.306255 0.675613" quat="0.901194 -0.118412 0.0602826 0.412545" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0722314 0.0269244 0.001" pos="0.0756461 -0.56325 0.75398" quat="0.0022927 0.355714 0.228767 0.906161" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0502659 0.0180754 0.001" pos="0.163325 -0.324168 0.715437" quat="0.889044 -0.262839 -0.0735675 0.367565" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0684867 0.0210121 0.001" pos="-0.0807428 -0.259492 0.57349" quat="0.578417 -0.430152 -0.0524166 0.691126" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0403432 0.015 0.001" pos="0.193173 -0.398489 0.747675" quat="0.812193 0.504866 0.135677 0.25893" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119323 0.0464374 0.001" pos="0.269733 -0.66415 0.741367" quat="0.741467 0.506769 -0.246982 -0.363885" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.111665 0.0485372 0.001" pos="0.0694738 -0.280986 0.697282" quat="0.940588 -0.0852792 0.065598 0.322053" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0784978 0.0252335 0.001" pos="0.190587 -0.311614 0.72878" quat="0.861677 0.396117 0.093597 0.303059" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0664241 0.0289899 0.001" pos="0.0799199 -0.382113 0.794678" quat="0.233442 0.129878 0.105345 0.957883" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0673247 0.0260723 0.001" pos="0.0709236 -0.429356 0.74002" quat="0.0984285 -0.394833 0.11616 -0.906049" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0691732 0.022841 0.001" pos="-0.196291 -0.673396 0.559931" quat="0.62867 -0.258677 -0.464366 -0.567647" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.052689 0.0205081 0.001" pos="0.152433 -0.546483 0.800344" quat="0.091756 0.465636 0.00462689 0.880195" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.124672 0.05 0.001" pos="0.0561864 -0.543395 0.769137" quat="0.473567 0.220362 -0.448666 0.725172" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0654793 0.019905 0.001" pos="0.0754838 -0.5154 0.781002" quat="-0.00305108 0.258378 0.270727 0.927329" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.093935 0.0305573 0.001" pos="0.00211492 -0.262383 0.60386" quat="0.920998 0.218393 0.152819 0.284101" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0516394 0.0198478 0.001" pos="-0.018343 -0.425168 0.713253" quat="0.768923 -0.280845 -0.178063 -0.546057" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.104177 0.0369234 0.001" pos="-0.108267 -0.416982 0.553487" quat="0.599667 -0.343759 -0.238665 0.682106" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0709174 0.0231124 0.001" pos="0.150228 -0.513953 0.782143" quat="0.613158 0.311367 -0.06717 0.722894" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115604 0.039755 0.001" pos="-0.160996 -0.293004 0.520906" quat="0.414228 -0.159636 0.113045 0.888905" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0793586 0.0271012 0.001" pos="-0.181244 -0.587547 0.605211" quat="0.280968 -0.214771 0.281597 -0.891983" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.108199 0.0333301 0.001" pos="-0.230346 -0.55703 0.528231" quat="-0.0063267 0.230858 -0.364274 -0.902202" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0816849 0.0291571 0.001" pos="0.0668322 -0.450154 0.817742" quat="0.195649 -0.183153 -0.188518 -0.944795" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0424807 0.0177099 0.001" pos="0.205799 -0.577251 0.696568" quat="0.941738 -0.222959 0.0528495 0.246224" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0546594 0.0222017 0.001" pos="-0.0760116 -0.308527 0.710262" quat="0.444782 0.0254292 -0.0668644 0.892777" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0828462 0.0325644 0.001" pos="0.0859852 -0.580624 0.764915" quat="0.177644 0.423094 -0.123551 0.879869" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.118589 0.0384539 0.001" pos="0.0295576 -0.66763 0.636718" quat="0.845192 -0.189336 -0.056632 -0.496584" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0586817 0.0219507 0.001" pos="-0.0689737 -0.347012 0.562137" quat="0.690706 0.0634356 0.167588 0.700582" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.105821 0.0325662 0.001" pos="0.229061 -0.663151 0.630172" quat="0.90831 -0.34725 0.203048 -0.114725" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0910655 0.0322803 0.001" pos="-0.209215 -0.636786 0.585646" quat="0.169412 -0.589109 -0.169625 -0.771672" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0417447 0.0165114 0.001" pos="0.20875 -0.514778 0.777035" quat="0.990562 -0.129026 -0.0389496 -0.0249541" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0799484 0.0318862 0.001" pos="0.0549123 -0.572428 0.707611" quat="-0.0872128 0.457718 0.428663 0.774039" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0427531 0.0178741 0.001" pos="0.193716 -0.497468 0.699089" quat="0.786233 -0.230593 -0.0708278 -0.5689" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0834122 0.0268209 0.001" pos="0.115935 -0.516405 0.716826" quat="0.589513 0.296672 -0.0674684 0.74827" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0707738 0.0305095 0.001" pos="0.229781 -0.521499 0.740501" quat="0.904418 0.424759 0.00467202 0.039811" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.065047 0.0260024 0.001" pos="0.0419982 -0.381075 0.72581" quat="-0.0311792 0.115878 0.329161 0.936618" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.112394 0.0412321 0.001" pos="0.177033 -0.555791 0.791171" quat="0.751707 0.279646 -0.242012 0.546045" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.11936 0.0386068 0.001" pos="-0.104114 -0.244777 0.729614" quat="0.459497 0.111413 0.132324 0.871172" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.053776 0.0181143 0.001" pos="0.137391 -0.666338 0.699773" quat="0.52276 -0.472239 0.306122 -0.640313" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0508657 0.0212548 0.001" pos="0.167851 -0.357461 0.776551" quat="0.741062 -0.297394 -0.207588 0.565058" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0513961 0.0190359 0.001" pos="-0.143396 -0.358444 0.573878" quat="0.157015 0.111081 0.477102 0.857544" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0491475 0.0189243 0.001" pos="-0.245714 -0.542751 0.442605" quat="0.494612 -0.136482 0.58144 0.631394" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0759997 0.0250723 0.001" pos="0.0730768 -0.59708 0.730589" quat="0.299832 -0.330833 -0.17938 -0.876626" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0709255 0.0262355 0.001" pos="0.205488 -0.63632 0.657521" quat="0.91933 0.357908 0.0544018 -0.154188" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.117542 0.042573 0.001" pos="0.0753797 -0.624083 0.619478" quat="0.962395 -0.00977814 -0.0860701 -0.257471" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0536602 0.0195982 0.001" pos="-0.135401 -0.546033 0.523213" quat="0.70542 0.314186 -0.0555642 0.632915" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.121756 0.0399781 0.001" pos="-0.00866379 -0.329997 0.692501" quat="0.169211 -0.0847679 -0.0632163 0.979891" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.117826 0.039222 0.001" pos="0.312629 -0.525439 0.702187" quat="0.949405 0.225986 0.203729 0.0778085" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.115397 0.0445865 0.001" pos="0.246581 -0.576273 0.738299" quat="0.952447 -0.063115 -0.157218 0.253268" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.103016 0.0329465 0.001" pos="0.252653 -0.608512 0.711961" quat="0.920424 -0.36166 -0.0830007 0.123013" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.118071 0.05 0.001" pos="-0.143239 -0.299281 0.7393" quat="0.26855 0.145408 -0.0494228 0.950944" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.113988 -0.344564 0.3" quat="0.964691 0 0 -0.263385" material="board"/>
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
    <body name="avocado" pos="-0.00398799 -0.384564 0.591455" quat="0.999832 -0.0153754 0.00999522 0">
      <geom name="avocado_body" type="ellipsoid" size="0.022392 0.022392 0.0279251" pos="0 0 -0.00310374" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195155 0.0195155 0.0269472" pos="0 0 0.00408163" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0290289 0.000943811 -0.000159192 0.0613119" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000943811 -0.000159192 0.0613119 0.00377524 -0.000636766 0.0935949" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00377524 -0.000636766 0.0935949 0.0084943 -0.00143272 0.125878" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00620266 -0.0558934 0.639513" xyaxes="-0.999977 -0.00673812 0 0.000974857 -0.144675 0.989479" fovy="69.4"/>
  </worldbody>
</mujoco>
