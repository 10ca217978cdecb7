<mujoco model="hard-v2-111">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.34417" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.34417 0.053975 -0.693343 0.5527" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.053975 -0.693343 0.5527 0.176662 -0.795406 0.657009" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.176662 -0.795406 0.657009 0.21362 -0.891546 0.72269" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.176662 -0.795406 0.657009 0.295131 -0.820017 0.749533" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.176662 -0.795406 0.657009 0.221217 -0.894319 0.712952" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.053975 -0.693343 0.5527 0.109618 -0.769156 0.734876" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.109618 -0.769156 0.734876 0.110861 -0.796141 0.882321" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.109618 -0.769156 0.734876 0.103696 -0.770874 0.883908" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.109618 -0.769156 0.734876 0.100765 -0.847254 0.858768" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.053975 -0.693343 0.5527 0.0275219 -0.847232 0.684227" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0275219 -0.847232 0.684227 -0.00214588 -0.901957 0.785605" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0275219 -0.847232 0.684227 -0.0332125 -0.90817 0.771528" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0275219 -0.847232 0.684227 0.048842 -0.88901 0.807216" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.34417 0.119249 -0.458562 0.567683" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.119249 -0.458562 0.567683 0.207821 -0.464334 0.707089" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.207821 -0.464334 0.707089 0.273792 -0.418383 0.774365" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.207821 -0.464334 0.707089 0.287765 -0.435125 0.76465" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.207821 -0.464334 0.707089 0.230732 -0.476501 0.829887" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.119249 -0.458562 0.567683 0.157469 -0.361789 0.694978" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.157469 -0.361789 0.694978 0.158025 -0.350929 0.702021" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.157469 -0.361789 0.694978 0.15562 -0.353613 0.711674" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.34417 -0.0654046 -0.489445 0.505744" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0654046 -0.489445 0.505744 -0.149354 -0.520111 0.583252" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.149354 -0.520111 0.583252 -0.213399 -0.5368 0.608937" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.149354 -0.520111 0.583252 -0.207297 -0.570974 0.632507" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0654046 -0.489445 0.505744 -0.1069 -0.499948 0.627793" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.1069 -0.499948 0.627793 -0.163948 -0.456599 0.701756" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.1069 -0.499948 0.627793 -0.102698 -0.522624 0.717538" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.1069 -0.499948 0.627793 -0.115446 -0.468365 0.70499" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0654046 -0.489445 0.505744 -0.0782338 -0.399106 0.607578" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0782338 -0.399106 0.607578 -0.0971607 -0.332527 0.642387" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0782338 -0.399106 0.607578 -0.112418 -0.332243 0.629916" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.15562 -0.353613 0.711674 0.0795488 -0.328533 0.698122" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0675624 0.0228012 0.001" pos="0.290643 -0.741163 0.721114" quat="0.876348 -0.0576403 -0.100375 0.467565" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0435026 0.0170757 0.001" pos="-0.0543331 -0.920236 0.770895" quat="0.191816 0.0630492 0.099908 -0.974295" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.123864 0.0471729 0.001" pos="0.400196 -0.837201 0.663674" quat="0.91067 -0.266922 0.314743 0.0192328" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0695227 0.0272903 0.001" pos="0.176346 -0.844181 0.870173" quat="0.941423 -0.0472118 -0.0489962 -0.330291" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0639733 0.0197952 0.001" pos="0.166272 -0.851775 0.89076" quat="0.922206 0.0189703 -0.0657613 -0.380595" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0861079 0.0291691 0.001" pos="0.0976712 -0.895286 0.883082" quat="0.654675 -0.0799133 0.0473107 -0.750184" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0487002 0.0160197 0.001" pos="-0.0710423 -0.905756 0.719756" quat="0.196655 0.142413 0.361056 -0.90038" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0719525 0.0217445 0.001" pos="0.303215 -0.832944 0.653785" quat="0.915851 -0.208374 0.333411 -0.0814563" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108243 0.0433867 0.001" pos="0.00293569 -0.803717 0.883416" quat="0.535168 0.165382 -0.344912 0.75318" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0680294 0.0249119 0.001" pos="0.231092 -0.905726 0.642257" quat="0.77886 0.305584 0.206566 -0.507273" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0948544 0.0337068 0.001" pos="-0.137206 -0.905469 0.739977" quat="0.0779128 -0.105489 0.571756 0.809874" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0560389 0.0250784 0.001" pos="-0.0586309 -0.94157 0.76867" quat="0.319357 0.0211518 0.314025 -0.893841" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0688018 0.0285715 0.001" pos="-0.193866 -0.473427 0.678101" quat="0.0507996 0.0703634 0.150948 0.984725" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.116598 0.0408023 0.001" pos="-0.0162927 -0.800109 0.916" quat="-0.0418597 -0.123018 0.427031 -0.894851" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.114108 0.05 0.001" pos="-0.150712 -0.261465 0.552142" quat="0.310654 -0.434133 -0.0944599 0.840298" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0758434 0.0284635 0.001" pos="-0.174793 -0.329725 0.689482" quat="0.0189063 0.268994 -0.0103403 0.962901" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0758476 0.03155 0.001" pos="0.0866559 -0.90478 0.78771" quat="0.573784 0.27595 -0.100074 -0.764597" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.075405 0.0268679 0.001" pos="0.351642 -0.435274 0.737095" quat="0.880176 0.43553 0.125094 -0.141259" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0406236 0.015 0.001" pos="-0.0552725 -0.302637 0.663505" quat="0.933005 -0.0776732 -0.225873 0.269164" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0905158 0.0395696 0.001" pos="0.295334 -0.322371 0.736627" quat="0.753801 -0.187454 0.08017 0.624674" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0709414 0.0293714 0.001" pos="0.262685 -0.894541 0.725781" quat="0.671073 -0.356935 0.220818 -0.611145" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0655453 0.0261916 0.001" pos="0.0992768 -0.947669 0.790776" quat="0.87803 -0.223205 0.164931 -0.389923" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118897 0.0437009 0.001" pos="0.338279 -0.504053 0.854556" quat="0.860688 0.00491671 -0.350029 -0.369692" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.12125 0.0489744 0.001" pos="-0.0622885 -0.308295 0.770161" quat="0.691302 0.383847 -0.463504 0.399909" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0554238 0.0209001 0.001" pos="0.169858 -0.757205 0.902244" quat="0.983533 -0.0435083 -0.149399 0.0919194" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0420818 0.015 0.001" pos="-0.213577 -0.518794 0.654117" quat="0.110294 0.572716 0.0472074 0.810927" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0507533 0.0186137 0.001" pos="0.129405 -0.739491 0.910076" quat="0.773684 -0.205961 -0.393151 0.452134" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0871312 0.0391582 0.001" pos="0.0858721 -0.898445 0.826815" quat="0.869997 -0.384065 -0.267746 -0.154635" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0993771 0.0338446 0.001" pos="0.219919 -0.792666 0.815068" quat="0.462181 0.468807 -0.453459 0.600819" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105571 0.0358659 0.001" pos="0.075104 -0.267151 0.690789" quat="0.390571 -0.111931 -0.0632891 0.911548" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0449948 0.0188955 0.001" pos="0.225364 -0.930442 0.680815" quat="0.769172 -0.150761 0.490331 -0.381079" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0420022 0.0181146 0.001" pos="-0.154878 -0.357367 0.636471" quat="0.00924888 -0.130531 -0.0366523 -0.990723" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0652716 0.0263026 0.001" pos="0.169667 -0.747159 0.895892" quat="0.917806 0.157278 -0.138794 0.337093" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0712635 0.0259742 0.001" pos="0.269829 -0.901056 0.663672" quat="0.895346 0.291931 0.165339 -0.292909" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.114033 0.05 0.001" pos="0.118756 -0.990015 0.777585" quat="0.868603 -0.160345 0.152476 -0.443361" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0579834 0.0200866 0.001" pos="-0.0622179 -0.895434 0.741201" quat="0.0952182 0.0473121 -0.0668028 -0.992085" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.124728 0.05 0.001" pos="0.380078 -0.91099 0.686037" quat="0.791151 0.421964 0.0527365 -0.439598" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0986197 0.0433088 0.001" pos="0.101514 -0.85047 0.791675" quat="0.901179 -0.231619 -0.365337 -0.0275089" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0526393 0.0223478 0.001" pos="0.0897773 -0.342999 0.715503" quat="0.0985026 0.0324716 -0.197294 0.974842" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.119454 0.0393258 0.001" pos="0.370816 -0.525942 0.73083" quat="0.941534 -0.0101672 0.0776605 -0.327689" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.119035 0.0367743 0.001" pos="-0.0445766 -0.252073 0.558479" quat="0.819448 0.0227842 0.34059 0.460417" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108622 0.0488592 0.001" pos="0.371689 -0.449396 0.681922" quat="0.93229 0.204234 0.28273 -0.0958504" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.074561 0.0318478 0.001" pos="0.0043542 -0.979757 0.747948" quat="0.708069 -0.0794112 0.233011 -0.661844" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.113519 0.0396722 0.001" pos="0.38464 -0.730135 0.728883" quat="0.88153 0.266716 0.193447 0.338151" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110952 0.0428066 0.001" pos="-0.216447 -0.306991 0.563552" quat="-0.0188167 -0.294404 -0.396074 0.869539" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0608432 0.0213452 0.001" pos="0.180286 -0.928403 0.766944" quat="0.418412 -0.23471 -0.417937 -0.771474" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0611471 0.0270672 0.001" pos="0.176748 -0.79331 0.809315" quat="0.88609 -0.41174 -0.0625083 -0.203487" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0747541 0.0247863 0.001" pos="0.0843223 -0.881672 0.888313" quat="0.486259 -0.340162 0.414155 -0.690158" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0876767 0.029889 0.001" pos="0.263397 -0.491537 0.829756" quat="0.505772 -0.583804 -0.107743 -0.625906" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0915212 0.0408183 0.001" pos="0.102128 -0.697947 0.914489" quat="0.673305 0.0788726 -0.239923 0.694893" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0960755 0.0396279 0.001" pos="0.341624 -0.725799 0.785578" quat="0.804709 0.248448 -0.0355216 0.53801" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0933453 0.0382266 0.001" pos="0.215778 -0.575689 0.766131" quat="0.625037 -0.330482 0.232925 -0.667724" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.104877 0.0353548 0.001" pos="0.339582 -0.497656 0.681745" quat="0.855412 0.431907 0.0985987 -0.268339" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.117643 0.0404912 0.001" pos="0.0606865 -0.951979 0.795903" quat="0.561436 0.165362 0.024607 -0.810456" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0440842 0.0176868 0.001" pos="0.150972 -0.821154 0.865537" quat="0.951843 -0.0578083 -0.292753 0.0703475" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0415239 0.015 0.001" pos="0.151579 -0.799155 0.855831" quat="0.917906 -0.2564 -0.0654939 -0.295664" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0928464 0.0365304 0.001" pos="-0.0255367 -0.41329 0.712431" quat="0.882789 0.364532 0.0349432 0.294243" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0459569 0.0204544 0.001" pos="-0.133845 -0.411039 0.728846" quat="0.852247 0.143524 -0.181734 0.469094" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0917612 0.0335413 0.001" pos="-0.0858713 -0.91723 0.72144" quat="0.206768 0.0422 0.211622 -0.954297" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0997162 0.0386737 0.001" pos="-0.304663 -0.516162 0.646374" quat="0.227845 0.0875874 0.0472489 0.968598" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0757449 0.0264936 0.001" pos="0.0523006 -0.90979 0.820539" quat="0.453754 -0.143984 0.49853 -0.724461" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0669528 0.0232618 0.001" pos="-0.0739542 -0.938075 0.769627" quat="0.246404 0.0343075 0.265932 -0.931337" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0986899 0.0399809 0.001" pos="0.236382 -0.403325 0.880663" quat="0.0548919 0.576593 0.0373291 0.81433" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0478536 0.0201546 0.001" pos="-0.0136087 -0.881921 0.800063" quat="-0.02133 -0.223716 0.251997 -0.941272" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.059362 0.0196075 0.001" pos="0.296619 -0.86835 0.691679" quat="0.874976 0.0406789 0.194457 -0.44153" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0908085 0.0295721 0.001" pos="0.195447 -0.812298 0.869181" quat="0.928156 -0.26812 -0.256424 -0.0297415" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0787979 0.0284477 0.001" pos="0.0760316 -0.877035 0.856114" quat="0.561845 0.0123275 -0.0826538 -0.823011" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0915699 0.0302219 0.001" pos="0.013948 -0.996719 0.755929" quat="0.792009 0.194137 -0.147 -0.559842" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0413927 0.015 0.001" pos="0.0728374 -0.860497 0.795221" quat="0.467827 0.0427985 0.177226 -0.864811" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0895707 0.0350685 0.001" pos="0.0131831 -1.00041 0.788062" quat="0.821765 -0.215734 0.0418176 -0.52575" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0650812 0.026357 0.001" pos="0.197103 -0.952412 0.67652" quat="0.546732 0.333537 0.015619 -0.76785" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0466491 0.0209144 0.001" pos="0.310099 -0.827096 0.687735" quat="0.916944 0.222762 0.271438 -0.189506" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0687385 0.0295912 0.001" pos="-0.0505366 -0.587746 0.717671" quat="0.867519 -0.243363 0.108129 -0.420112" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118367 0.0470818 0.001" pos="-0.241293 -0.50924 0.728683" quat="0.173602 0.5643 -0.0854389 0.802576" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0498274 0.0173521 0.001" pos="0.252599 -0.896503 0.659173" quat="0.903742 -0.131394 0.359158 -0.192334" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0461935 0.0198527 0.001" pos="-0.241594 -0.530029 0.607775" quat="0.173505 -0.0354844 0.0405605 0.983357" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0930626 0.0300645 0.001" pos="-0.17739 -0.653233 0.580664" quat="0.684761 0.243568 -0.0305127 -0.686182" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114186 0.0426236 0.001" pos="0.180999 -0.869021 0.906925" quat="0.885886 -0.113078 -0.0900173 -0.440813" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120107 0.0490477 0.001" pos="0.275677 -0.353884 0.8364" quat="0.829191 -0.00113341 -0.167008 0.533432" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0919804 0.0315628 0.001" pos="0.0216131 -1.00247 0.763651" quat="0.688867 0.359854 -0.197868 -0.59734" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121305 0.048532 0.001" pos="-0.0226467 -0.271659 0.568138" quat="0.84594 -0.130516 0.115466 0.504002" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0519942 0.018434 0.001" pos="-0.0635648 -0.849561 0.742337" quat="0.242351 0.057039 -0.129499 0.959814" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0401344 0.015 0.001" pos="0.252468 -0.468778 0.787876" quat="0.694243 -0.34005 -0.342348 -0.534033" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.100146 0.0403657 0.001" pos="-0.27201 -0.595097 0.529608" quat="0.300181 0.385642 0.018031 -0.872265" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0863618 0.0295037 0.001" pos="-0.0480424 -0.394359 0.704005" quat="0.741961 0.528396 0.220909 0.348554" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0461793 0.0194935 0.001" pos="0.133832 -0.821804 0.899165" quat="0.855388 0.120469 -0.212707 -0.456677" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121669 0.05 0.001" pos="0.264391 -0.320985 0.686032" quat="0.741295 -0.238285 0.0411447 0.626106" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0977525 0.0302338 0.001" pos="0.228473 -0.371383 0.870608" quat="0.684949 0.144311 -0.11514 0.704813" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0934254 0.0380527 0.001" pos="0.00640129 -0.792255 0.907142" quat="0.0598015 0.121958 -0.338614 0.931069" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.118361 0.0466893 0.001" pos="-0.190065 -0.559602 0.766145" quat="0.513497 -0.259912 -0.255862 -0.776725" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124858 0.05 0.001" pos="0.0932954 -0.668046 0.925385" quat="0.466566 0.469086 0.248261 0.70756" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0561173 0.0175195 0.001" pos="-0.146915 -0.401083 0.66415" quat="0.656625 -0.236116 -0.113951 0.707183" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.123661 0.0413281 0.001" pos="-0.112832 -0.829536 0.790676" quat="0.246502 0.0413464 -0.463989 0.849848" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0656898 0.0228291 0.001" pos="0.322094 -0.413967 0.71384" quat="0.956543 0.010286 0.269844 0.110015" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0940355 0.0400067 0.001" pos="-0.304344 -0.523043 0.64567" quat="0.221828 0.0759462 0.0600776 0.970265" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0850087 0.0271849 0.001" pos="0.0858162 -0.70881 0.922452" quat="0.602558 -0.108738 -0.470149 0.635657" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0607503 0.0244528 0.001" pos="0.163624 -0.915353 0.741382" quat="0.388295 -0.180367 -0.29106 -0.855558" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.110439 0.0447727 0.001" pos="0.156033 -0.926301 0.761172" quat="0.869421 -0.447143 0.112778 -0.177346" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0718528 0.0259933 0.001" pos="0.195094 -0.796369 0.89917" quat="0.982978 0.13737 -0.121485 0.0111832" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0976246 0.036445 0.001" pos="0.19846 -0.856084 0.847618" quat="0.868998 -0.368188 0.0656088 -0.323999" material="leaf"/>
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
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0481142 -0.374516 0.583011" quat="0.987851 -0.141765 0.0636649 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209136 0.0209136 0.0258349" pos="0 0 -0.00334891" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0178316 0.0178316 0.0247798" pos="0 0 0.00440404" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0271838 0.00176341 0.00125852 0.0602508" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00176341 0.00125852 0.0602508 0.00705363 0.00503407 0.0933178" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00705363 0.00503407 0.0933178 0.0158707 0.0113266 0.126385" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00321581 0.000989016 0.565023" xyaxes="-0.997268 -0.0738718 0 -0.00858817 0.11594 0.993219" fovy="69.4"/>
  </worldbody>
</mujoco>
