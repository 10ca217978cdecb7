<mujoco model="hard-v2-116">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307876" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307876 -0.0270629 -0.576643 0.483545" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0270629 -0.576643 0.483545 -0.112888 -0.575619 0.573736" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.112888 -0.575619 0.573736 -0.171639 -0.534648 0.636269" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.112888 -0.575619 0.573736 -0.146043 -0.584956 0.647942" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0270629 -0.576643 0.483545 -0.091097 -0.657771 0.59745" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.091097 -0.657771 0.59745 -0.10279 -0.702463 0.677526" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.091097 -0.657771 0.59745 -0.171905 -0.670471 0.667349" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0270629 -0.576643 0.483545 -0.14514 -0.587016 0.557183" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.14514 -0.587016 0.557183 -0.237136 -0.571362 0.562463" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.14514 -0.587016 0.557183 -0.238193 -0.542029 0.581151" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.307876 0.136731 -0.630198 0.545349" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.136731 -0.630198 0.545349 0.265948 -0.61473 0.698721" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.265948 -0.61473 0.698721 0.304305 -0.581543 0.826716" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.265948 -0.61473 0.698721 0.377044 -0.669018 0.77744" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.136731 -0.630198 0.545349 0.292651 -0.751935 0.671724" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.292651 -0.751935 0.671724 0.361818 -0.864071 0.790778" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.292651 -0.751935 0.671724 0.410411 -0.778244 0.7889" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.292651 -0.751935 0.671724 0.369588 -0.754687 0.804964" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.307876 -0.0106696 -0.481672 0.483501" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0106696 -0.481672 0.483501 -0.0614601 -0.399485 0.548761" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0614601 -0.399485 0.548761 -0.113111 -0.357675 0.598857" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0614601 -0.399485 0.548761 -0.107724 -0.344731 0.567167" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0614601 -0.399485 0.548761 -0.108077 -0.367373 0.608404" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0106696 -0.481672 0.483501 0.0236118 -0.394437 0.560535" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0236118 -0.394437 0.560535 0.0157738 -0.340858 0.613558" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0236118 -0.394437 0.560535 0.0170766 -0.338606 0.616751" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0236118 -0.394437 0.560535 0.0720075 -0.340433 0.614177" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.265948 -0.61473 0.698721 -0.00881252 -0.351536 0.645237" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0605863 0.0262937 0.001" pos="0.279478 -0.69649 0.744642" quat="0.619994 -0.189142 -0.0649704 -0.75869" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0902381 0.0290624 0.001" pos="0.256388 -0.880608 0.744124" quat="0.40875 -0.119783 0.0393443 -0.903896" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0763801 0.0328189 0.001" pos="-0.196539 -0.360742 0.552819" quat="0.109124 0.0461217 0.322508 -0.939124" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0953522 0.0326914 0.001" pos="-0.193607 -0.760475 0.659338" quat="0.290255 0.0411462 0.0882318 -0.951984" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0834541 0.034092 0.001" pos="0.375221 -0.742233 0.866089" quat="0.504947 0.362762 -0.43896 0.648649" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.10804 0.0464916 0.001" pos="0.216409 -0.621371 0.903049" quat="0.160903 -0.341943 0.0380339 -0.925061" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0592136 0.0249465 0.001" pos="-0.0946373 -0.294344 0.519288" quat="0.68728 -0.262756 0.194252 0.648746" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.100351 0.0380009 0.001" pos="0.346164 -0.86366 0.792847" quat="0.679797 -0.23149 0.0154991 -0.695735" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0921107 0.0296946 0.001" pos="0.503595 -0.762931 0.739224" quat="0.931228 -0.26967 0.20471 0.13486" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.113616 0.0341605 0.001" pos="0.432103 -0.586281 0.820791" quat="0.982275 0.186234 0.0106977 -0.0183773" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0494778 0.0185203 0.001" pos="0.420978 -0.754127 0.768954" quat="0.926737 0.349616 0.129212 -0.0472456" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0983096 0.0335389 0.001" pos="-0.106356 -0.445728 0.679592" quat="0.63598 -0.201387 -0.426349 -0.610901" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0848978 0.0335514 0.001" pos="-0.233351 -0.523112 0.56376" quat="0.212015 -0.210799 0.30046 0.905725" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0921187 0.0300867 0.001" pos="0.48488 -0.840219 0.743209" quat="0.913452 0.114921 0.190624 -0.340677" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10181 0.0435554 0.001" pos="0.357371 -0.707942 0.885802" quat="0.623105 -0.165924 -0.628623 -0.434791" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0734551 0.0243987 0.001" pos="0.430277 -0.60829 0.813533" quat="0.89418 0.0367486 -0.212026 0.392603" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0793853 0.0310514 0.001" pos="-0.116935 -0.47879 0.677268" quat="0.831414 0.178742 -0.246563 0.464768" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0616932 0.0268134 0.001" pos="-0.134519 -0.498394 0.690782" quat="0.832571 -0.185361 -0.487124 0.187556" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0579032 0.023119 0.001" pos="0.395715 -0.916008 0.752457" quat="0.855684 0.0168784 0.29882 -0.422169" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0846335 0.0377872 0.001" pos="-0.2107 -0.461572 0.599201" quat="0.647806 0.239076 0.0620526 0.720653" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0709864 0.0241543 0.001" pos="0.418112 -0.613124 0.827547" quat="0.858113 0.0815971 -0.304479 0.405309" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0472885 0.0175628 0.001" pos="-0.155185 -0.619391 0.686774" quat="0.618646 0.248774 -0.232412 0.708078" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112063 0.0396975 0.001" pos="-0.288876 -0.627645 0.522455" quat="0.287986 0.128401 0.209453 -0.925585" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0752659 0.0263909 0.001" pos="-0.133102 -0.290956 0.571676" quat="0.433519 -0.385853 -0.282879 0.763648" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0654295 0.0210678 0.001" pos="-0.106737 -0.317639 0.635521" quat="0.524924 0.426872 -0.298902 0.672973" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0928343 0.0350383 0.001" pos="-0.275829 -0.471703 0.548356" quat="0.566206 -0.00115039 0.113859 0.816361" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0831481 0.0341439 0.001" pos="-0.316808 -0.589012 0.545862" quat="0.315447 -0.000839846 0.57191 -0.757239" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.115667 0.0479221 0.001" pos="0.434508 -0.75281 0.698952" quat="0.861686 -0.0289832 0.341836 -0.373906" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0745301 0.0244787 0.001" pos="0.386372 -0.920538 0.730575" quat="0.808372 0.165561 0.215852 -0.522047" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0847035 0.0262896 0.001" pos="0.379531 -0.850559 0.828326" quat="0.50305 -0.549112 0.362523 -0.560352" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0807263 0.030647 0.001" pos="0.235717 -0.52001 0.828949" quat="0.252297 0.345029 0.469067 0.772837" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0878209 0.0274416 0.001" pos="0.344477 -0.746447 0.826183" quat="0.559916 -0.289526 -0.095436 -0.770429" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120261 0.0401024 0.001" pos="0.474919 -0.584969 0.758778" quat="0.849964 0.428859 0.171793 0.253237" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.105947 0.0381006 0.001" pos="0.0948083 -0.352629 0.708345" quat="0.901364 -0.0942756 -0.408887 -0.107082" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0559435 0.0179024 0.001" pos="0.419742 -0.85382 0.757029" quat="0.990551 -0.070146 0.108133 -0.0468494" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.119755 0.0402505 0.001" pos="0.422073 -0.959895 0.71863" quat="0.830139 0.192939 0.204833 -0.481339" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0823303 0.0336035 0.001" pos="-0.0397223 -0.31601 0.60379" quat="0.768283 0.221819 -0.189016 0.569921" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.055262 0.0204724 0.001" pos="0.372102 -0.71784 0.731528" quat="0.750315 -0.285241 0.424988 -0.418391" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0654225 0.0290981 0.001" pos="-0.1645 -0.598233 0.682636" quat="0.606307 0.113939 -0.252718 0.745348" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.052438 0.0184542 0.001" pos="0.0530376 -0.333975 0.531587" quat="0.803383 -0.117145 0.273367 0.515871" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.11845 0.05 0.001" pos="0.0524338 -0.226075 0.556202" quat="0.524015 -0.602298 -0.229723 0.556662" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0451698 0.0171125 0.001" pos="-0.068054 -0.354321 0.60196" quat="0.499011 0.523207 -0.108775 0.68221" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0601735 0.025574 0.001" pos="-0.203619 -0.604452 0.684285" quat="0.537642 0.00142853 -0.207352 0.817279" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0684087 0.0284823 0.001" pos="0.442595 -0.857684 0.780706" quat="0.96539 0.257884 0.0385758 0.00541723" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114206 0.0494957 0.001" pos="-0.330445 -0.615335 0.543461" quat="0.290126 -0.100971 0.688262 -0.657212" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.067963 0.0227803 0.001" pos="-0.13296 -0.424303 0.663383" quat="0.414339 -0.422325 0.0217547 -0.80591" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0905524 0.0385661 0.001" pos="0.381771 -0.518709 0.800033" quat="0.916762 -0.209031 -0.00231447 0.340364" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0436756 0.0186091 0.001" pos="0.109169 -0.378824 0.595375" quat="0.988523 0.0104625 -0.0195931 -0.149427" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0429998 0.0176885 0.001" pos="-0.256598 -0.569039 0.538458" quat="0.26917 0.250545 0.380125 -0.848693" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0578723 0.0198082 0.001" pos="-0.25152 -0.556359 0.51558" quat="0.18195 -0.399328 0.359872 0.823361" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.121438 0.05 0.001" pos="0.244738 -0.917059 0.760346" quat="0.305488 -0.302539 0.480336 -0.764477" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.079567 0.0279578 0.001" pos="0.424399 -0.800368 0.743822" quat="0.991043 0.107019 -0.0238985 0.0762175" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0789132 0.030246 0.001" pos="-0.283115 -0.628545 0.603676" quat="0.337386 -0.212027 -0.0933673 -0.912413" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120216 0.05 0.001" pos="0.421781 -0.856059 0.732346" quat="0.894833 0.147731 -0.020105 -0.420767" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0406645 0.015 0.001" pos="-0.15566 -0.364369 0.582395" quat="-0.0322907 -0.201855 -0.382904 0.900886" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.11923 0.0408096 0.001" pos="0.384367 -0.878685 0.762684" quat="0.816544 0.0860571 -0.118564 -0.558385" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.118512 0.0447848 0.001" pos="-0.241629 -0.778124 0.630273" quat="0.469647 0.135332 0.0445806 -0.87128" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0483445 0.015 0.001" pos="0.409368 -0.73106 0.827856" quat="0.623017 0.370306 -0.146973 0.673143" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0440511 0.0192378 0.001" pos="-0.268964 -0.5657 0.542137" quat="0.198802 0.300619 0.12112 -0.924898" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0508672 0.0169387 0.001" pos="0.399774 -0.905849 0.756831" quat="0.885771 -0.0594658 0.313551 -0.336985" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0693992 0.0266185 0.001" pos="0.430423 -0.65449 0.719274" quat="0.918393 0.271763 0.284166 -0.0441519" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.103934 0.0401328 0.001" pos="-0.0975896 -0.320774 0.642808" quat="0.045442 0.126002 0.249042 0.959185" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107761 0.0329672 0.001" pos="0.406842 -0.870631 0.820434" quat="0.76981 -0.243159 0.101767 -0.5813" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0617189 0.0209528 0.001" pos="0.0880856 -0.35085 0.613759" quat="0.963056 -0.124336 -0.214118 0.105913" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103248 0.0382842 0.001" pos="-0.135947 -0.307067 0.675644" quat="0.258733 0.560103 -0.0774309 0.783164" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0490979 0.0167689 0.001" pos="0.391119 -0.885434 0.740268" quat="0.894594 0.100354 0.242457 -0.361724" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0885457 0.0316727 0.001" pos="-0.214673 -0.721533 0.593284" quat="0.33603 0.188892 0.182982 -0.90439" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.115425 0.0437768 0.001" pos="0.375875 -0.631914 0.848527" quat="0.718332 0.0899977 -0.148071 0.673776" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.115416 0.0378747 0.001" pos="0.0224116 -0.390256 0.73185" quat="0.602204 -0.393001 -0.418793 -0.554539" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0712027 0.0237664 0.001" pos="0.408793 -0.811869 0.828592" quat="0.908448 0.027844 -0.335354 0.247962" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0864195 0.0388025 0.001" pos="-0.149907 -0.490782 0.677131" quat="0.662263 0.136668 -0.148401 0.7216" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0437538 0.0182205 0.001" pos="0.322781 -0.86258 0.827984" quat="0.0872627 -0.462058 -0.00706913 -0.882518" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0649192 0.0244319 0.001" pos="-0.199934 -0.627935 0.611893" quat="0.314258 0.0108709 0.230288 -0.920919" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0670066 0.0218487 0.001" pos="-0.106094 -0.2835 0.512641" quat="0.664926 -0.260397 0.242856 0.656572" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0527512 0.0188971 0.001" pos="0.0628344 -0.286584 0.579482" quat="0.621979 -0.320487 -0.0573264 0.71214" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0683026 0.0251427 0.001" pos="-0.19983 -0.470506 0.594338" quat="0.552356 -0.0371563 0.358229 0.751794" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.109158 0.0329295 0.001" pos="-0.257493 -0.634487 0.624692" quat="0.225242 -0.0209573 0.493809 -0.839631" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0569756 0.0204631 0.001" pos="0.0564517 -0.291278 0.585967" quat="0.876343 -0.0885047 0.120201 0.457975" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0917125 0.0286047 0.001" pos="-0.0819956 -0.256267 0.61051" quat="0.703095 -0.389163 -0.345773 0.484407" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.11085 0.0463728 0.001" pos="-0.0229009 -0.312522 0.667803" quat="0.837312 0.256108 -0.268643 0.401432" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106141 0.0451529 0.001" pos="0.0926279 -0.376547 0.727957" quat="0.764437 0.0272971 -0.620499 -0.172833" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0757959 0.0296964 0.001" pos="-0.221788 -0.643578 0.588613" quat="0.366252 -0.160093 -0.0599307 -0.914679" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0782545 0.0262786 0.001" pos="-0.27534 -0.602648 0.617233" quat="0.309446 -0.193769 -0.194544 -0.910412" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0653139 0.0238177 0.001" pos="-0.00149851 -0.270699 0.5781" quat="0.458038 -0.417804 -0.172797 0.765364" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119682 0.0452553 0.001" pos="0.472868 -0.873283 0.726219" quat="0.888634 -0.0637205 0.221044 -0.396748" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0792652 0.0301753 0.001" pos="-0.119245 -0.635765 0.738086" quat="0.61865 0.154191 -0.428487 0.640232" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0495257 0.0183971 0.001" pos="-0.237016 -0.514383 0.528026" quat="0.459682 -0.354402 0.188216 0.792254" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0649696 0.0235253 0.001" pos="-0.186247 -0.38827 0.592333" quat="0.194228 0.0095971 0.137505 -0.971224" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0706809 0.0251635 0.001" pos="0.38181 -0.932336 0.744856" quat="0.723955 0.318509 0.0822577 -0.606363" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0469882 0.017007 0.001" pos="0.367395 -0.895725 0.739173" quat="0.773065 0.202337 0.179932 -0.573632" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0934284 0.0396553 0.001" pos="0.402079 -0.880366 0.787056" quat="0.654958 0.349156 -0.406656 -0.532682" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.105888 0.0433498 0.001" pos="0.273182 -0.471925 0.799088" quat="0.642596 -0.0510071 -0.112036 0.756251" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0813215 0.0320276 0.001" pos="0.356375 -0.921826 0.71738" quat="0.746333 0.000456807 0.313499 -0.587116" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0487109 0.0165748 0.001" pos="0.368282 -0.760164 0.824515" quat="0.158133 0.579363 -0.0467345 0.798216" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0952192 0.0358709 0.001" pos="0.37855 -0.808862 0.876793" quat="0.671341 0.397231 -0.363378 0.509377" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.06325 0.0259379 0.001" pos="-0.239556 -0.554915 0.608703" quat="0.105469 0.142993 -0.0117829 -0.984018" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0586072 0.0224586 0.001" pos="-0.0909663 -0.360147 0.664491" quat="0.767271 0.134701 -0.613028 0.131708" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.064637 0.0250317 0.001" pos="-0.123366 -0.655694 0.717379" quat="0.773473 0.0990278 -0.605895 0.157559" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.123361 0.0440014 0.001" pos="-0.193004 -0.353024 0.669962" quat="0.0308486 -0.415557 -0.047061 -0.907825" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0974687 0.0396985 0.001" pos="0.364504 -0.839846 0.863173" quat="0.469998 -0.355166 -0.224115 -0.776358" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.104494 0.0396964 0.001" pos="0.445098 -0.675847 0.839798" quat="0.785906 0.165815 -0.149316 0.576682" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0462155 0.015 0.001" pos="-0.158257 -0.701281 0.718454" quat="0.653889 -0.428839 -0.269889 -0.56186" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.116525 0.0491696 0.001" pos="0.418226 -0.72788 0.67488" quat="0.882273 0.0141754 0.338645 -0.326669" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0698676 0.0278175 0.001" pos="0.429778 -0.704349 0.819841" quat="0.797601 -0.0942335 -0.326061 0.498634" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0825988 0.0315574 0.001" pos="0.398545 -0.701365 0.679756" quat="0.941549 0.0535877 0.135402 0.303777" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0700293 0.0255652 0.001" pos="-0.152768 -0.428448 0.645547" quat="0.390861 -0.278353 0.0425224 -0.876321" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.110853 0.0446857 0.001" pos="0.487304 -0.855038 0.787535" quat="0.950469 0.308469 0.0233534 0.0301808" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.120133 0.047807 0.001" pos="0.169509 -0.610888 0.822153" quat="0.0273038 -0.303441 0.0110119 -0.952395" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.047579 0.0213951 0.001" pos="-0.0847267 -0.640567 0.683587" quat="0.676113 0.372217 -0.24029 0.588716" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0722907 0.0311896 0.001" pos="0.328565 -0.83692 0.858" quat="0.157767 0.580633 -0.0942432 0.793154" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0601546 0.0207424 0.001" pos="-0.152561 -0.476617 0.597243" quat="0.69039 0.0531615 0.202073 0.692605" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0590889 0.0241117 0.001" pos="0.362023 -0.615134 0.789334" quat="0.979573 0.124064 -0.0524123 -0.149322" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.112646 0.0398566 0.001" pos="-0.0936573 -0.252052 0.570645" quat="0.687467 -0.142576 -0.0504242 0.710294" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0691881 0.0275385 0.001" pos="-0.173029 -0.390372 0.566363" quat="0.0300687 0.152837 -0.30324 -0.940097" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0810075 0.0288476 0.001" pos="-0.0577303 -0.418532 0.659558" quat="0.694895 -0.358176 -0.427436 -0.454014" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0622844 0.0273083 0.001" pos="-0.117652 -0.757292 0.626048" quat="0.567441 0.230456 -0.079485 -0.7865" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0691958 0.0277721 0.001" pos="0.3733 -0.67425 0.812012" quat="0.750055 0.112712 -0.0815635 0.646576" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.107254 0.0331054 0.001" pos="-0.0746943 -0.41139 0.712826" quat="0.765904 -0.156448 -0.534471 -0.321334" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110109 0.0367918 0.001" pos="0.426442 -0.561731 0.813992" quat="0.864133 -0.494887 -0.00695083 0.0911704" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0921789 0.0339748 0.001" pos="-0.0506334 -0.325462 0.666372" quat="0.709536 0.448343 -0.261771 0.47647" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0667418 0.0261126 0.001" pos="-0.0392108 -0.285446 0.590531" quat="0.389319 -0.0642712 0.266804 0.87927" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.124042 0.05 0.001" pos="0.342792 -0.992727 0.741602" quat="0.65621 0.0311805 0.235456 -0.716224" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0618583 0.0228672 0.001" pos="0.422996 -0.613627 0.796016" quat="0.897138 -0.167548 -0.225243 0.341081" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0916399 0.0411091 0.001" pos="-0.159061 -0.298755 0.550025" quat="0.422375 -0.203141 0.100923 0.877581" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0429613 0.015 0.001" pos="-0.0818009 -0.317359 0.617857" quat="0.798386 -0.271189 -0.399379 0.359905" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.124468 0.05 0.001" pos="-0.108417 -0.830154 0.628989" quat="0.665213 0.176149 0.00468206 -0.725563" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0675348 0.025348 0.001" pos="-0.0800539 -0.291608 0.614532" quat="0.520724 0.591571 0.102875 0.606882" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0836019 0.0318329 0.001" pos="-0.233011 -0.61777 0.483889" quat="0.356197 0.332501 0.311333 -0.815867" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0643965 0.0231777 0.001" pos="0.345175 -0.829847 0.769919" quat="0.661323 0.333212 -0.447977 -0.500937" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.116044 0.0468033 0.001" pos="0.254782 -0.801064 0.83461" quat="0.204706 -0.403154 -0.0013329 -0.891942" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0886237 0.0355426 0.001" pos="-0.0140917 -0.38402 0.698171" quat="0.340718 -0.47703 -0.206868 -0.7833" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.12255 0.0482402 0.001" pos="0.0824229 -0.249986 0.519554" quat="0.737872 0.258466 0.490648 0.384714" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.101371 0.0349048 0.001" pos="-0.0482481 -0.377301 0.700134" quat="0.219273 -0.409612 -0.134855 -0.875186" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.11236 0.0354783 0.001" pos="0.395149 -0.536435 0.745805" quat="0.963318 -0.0660616 0.0499885 0.255254" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0578248 0.0188859 0.001" pos="-0.25187 -0.481676 0.542759" quat="0.59229 -0.235139 0.144518 0.756978" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0701207 0.0271146 0.001" pos="-0.136179 -0.291001 0.553662" quat="0.571625 -0.141134 0.243912 0.770606" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0716422 0.0223719 0.001" pos="0.264677 -0.636431 0.880787" quat="0.463547 -0.237556 -0.25579 -0.814409" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.100247 0.0371571 0.001" pos="-0.111011 -0.267025 0.483902" quat="0.252581 -0.641832 -0.281097 0.667263" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0624629 0.0217306 0.001" pos="-0.116722 -0.428064 0.646138" quat="0.564876 -0.217227 -0.328889 -0.724955" material="leaf"/>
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
    <body name="avocado" pos="-0.0221906 -0.347083 0.53892" quat="0.997328 -0.072747 -0.00666521 0">
      <geom name="avocado_body" type="ellipsoid" size="0.022321 0.022321 0.0240307" pos="0 0 -0.00282129" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0193092 0.0193092 0.0231418" pos="0 0 0.00371019" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.024852 0.00164289 -0.00220218 0.0513544" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00164289 -0.00220218 0.0513544 0.00657158 -0.00880874 0.0778568" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00657158 -0.00880874 0.0778568 0.014786 -0.0198197 0.104359" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00563501 -0.0196377 0.576079" xyaxes="-0.997525 0.0703192 0 -0.00759768 -0.107778 0.994146" fovy="69.4"/>
  </worldbody>
</mujoco>
