<mujoco model="hard-v1-204">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.321124" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.321124 0.00716452 -0.460779 0.501179" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00716452 -0.460779 0.501179 0.0452909 -0.378852 0.56907" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0452909 -0.378852 0.56907 0.0423493 -0.339655 0.632379" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0452909 -0.378852 0.56907 0.0741699 -0.315864 0.587638" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.00716452 -0.460779 0.501179 -0.0415351 -0.43334 0.629875" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0415351 -0.43334 0.629875 -0.119951 -0.402238 0.697135" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0415351 -0.43334 0.629875 -0.0900159 -0.371988 0.685393" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0415351 -0.43334 0.629875 -0.0877703 -0.374017 0.699065" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.00716452 -0.460779 0.501179 0.0353693 -0.363369 0.596239" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0353693 -0.363369 0.596239 0.0458178 -0.265145 0.62741" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0353693 -0.363369 0.596239 0.0713938 -0.26729 0.623167" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.321124 -0.0780255 -0.555865 0.548635" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0780255 -0.555865 0.548635 -0.0978735 -0.539291 0.711023" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0978735 -0.539291 0.711023 -0.153255 -0.536995 0.797277" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0978735 -0.539291 0.711023 -0.0805736 -0.485925 0.820195" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0978735 -0.539291 0.711023 -0.0884102 -0.508914 0.8345" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0780255 -0.555865 0.548635 -0.203309 -0.625711 0.636562" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.203309 -0.625711 0.636562 -0.301338 -0.625936 0.711812" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.203309 -0.625711 0.636562 -0.262262 -0.614833 0.725719" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.203309 -0.625711 0.636562 -0.290558 -0.621044 0.692206" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0780255 -0.555865 0.548635 -0.22649 -0.584632 0.666043" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.22649 -0.584632 0.666043 -0.299231 -0.662181 0.740517" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.22649 -0.584632 0.666043 -0.27795 -0.572655 0.777964" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.22649 -0.584632 0.666043 -0.307327 -0.536882 0.781606" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.321124 0.0392029 -0.625809 0.505915" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0392029 -0.625809 0.505915 0.120434 -0.723603 0.554906" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.120434 -0.723603 0.554906 0.201788 -0.778081 0.577195" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.120434 -0.723603 0.554906 0.146722 -0.804709 0.603237" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.120434 -0.723603 0.554906 0.203069 -0.769208 0.586929" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0392029 -0.625809 0.505915 0.0633194 -0.767435 0.576834" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.0633194 -0.767435 0.576834 0.0969234 -0.832404 0.659449" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.0633194 -0.767435 0.576834 0.0324865 -0.863275 0.598686" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.321124 0.0714558 -0.490944 0.494227" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0714558 -0.490944 0.494227 0.183932 -0.462186 0.582881" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.183932 -0.462186 0.582881 0.259666 -0.42089 0.601518" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.183932 -0.462186 0.582881 0.238007 -0.407502 0.649457" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0714558 -0.490944 0.494227 0.0936374 -0.415267 0.617306" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0936374 -0.415267 0.617306 0.141268 -0.373367 0.68745" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0936374 -0.415267 0.617306 0.0775638 -0.340003 0.681923" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0936374 -0.415267 0.617306 0.132524 -0.345943 0.656375" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.0773187 -0.387427 0.683424 0.00271708 -0.330079 0.687738" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.103905 0.037205 0.001" pos="-0.117447 -0.300093 0.617233" quat="0.558057 -0.0503816 0.386239 0.732703" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0571597 0.0252289 0.001" pos="-0.356256 -0.583423 0.76799" quat="0.287347 -0.0388768 0.0749141 -0.954101" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0907142 0.0312667 0.001" pos="-0.0400566 -0.283309 0.675938" quat="0.791272 -0.287786 -0.169379 0.512229" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0680316 0.0301407 0.001" pos="0.179341 -0.839993 0.652811" quat="0.816661 0.573903 0.00644027 -0.0604865" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0975348 0.0414591 0.001" pos="-0.195537 -0.56344 0.854038" quat="0.920839 -0.134983 -0.36572 -0.00914867" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.123467 0.0462641 0.001" pos="-0.283877 -0.675903 0.839762" quat="0.546249 -0.514455 -0.283382 -0.597196" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0707945 0.0219696 0.001" pos="0.217574 -0.838513 0.518378" quat="0.73437 0.229562 0.288644 -0.569812" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.081687 0.0315718 0.001" pos="0.0862813 -0.290452 0.601903" quat="0.578516 -0.0754821 0.247917 0.773407" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0990377 0.0317317 0.001" pos="0.204693 -0.8267 0.639416" quat="0.998724 0.0366561 0.0222882 -0.0266428" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.068972 0.0263767 0.001" pos="-0.336684 -0.558671 0.685898" quat="0.445681 -0.136384 -0.0486582 0.883403" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.105929 0.0390563 0.001" pos="-0.339704 -0.634481 0.632696" quat="-0.0105345 0.164739 -0.380454 -0.909947" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0528484 0.0187997 0.001" pos="0.0361794 -0.263922 0.566115" quat="0.420792 -0.430666 -0.034044 0.797685" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0963393 0.0324116 0.001" pos="0.169267 -0.862183 0.567258" quat="0.694528 0.116081 -0.0732259 -0.706253" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.124024 0.0423008 0.001" pos="-0.0769143 -0.467452 0.883816" quat="0.842617 0.190542 -0.336915 0.374404" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.067068 0.026642 0.001" pos="0.146026 -0.331837 0.579243" quat="0.832678 0.0711785 0.450991 0.313349" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0766766 0.0293997 0.001" pos="-0.154931 -0.464986 0.641026" quat="0.288755 0.00628653 0.369832 -0.883066" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0586571 0.0191548 0.001" pos="0.208492 -0.790244 0.628339" quat="0.97322 -0.0220234 -0.228742 0.00589744" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0441039 0.0165808 0.001" pos="-0.307892 -0.675751 0.742936" quat="0.653827 -0.130642 -0.263399 -0.697183" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0626693 0.0202565 0.001" pos="-0.13135 -0.416634 0.743882" quat="0.371225 -0.256199 -0.250527 -0.856615" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0940374 0.0323096 0.001" pos="-0.229567 -0.570534 0.73073" quat="0.190833 0.0851885 0.318007 -0.924769" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0539262 0.0199576 0.001" pos="0.0958594 -0.850263 0.605783" quat="0.333296 -0.151707 0.324642 -0.87207" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.118828 0.0422829 0.001" pos="-0.240891 -0.704114 0.849361" quat="0.826804 0.135205 -0.531909 -0.12324" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0424893 0.0166752 0.001" pos="-0.269345 -0.67521 0.659295" quat="0.42512 -0.262404 0.538602 -0.678472" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0653625 0.0249752 0.001" pos="-0.335959 -0.62315 0.764573" quat="0.31007 0.093148 -0.246058 -0.913584" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0492013 0.0165133 0.001" pos="-0.211759 -0.539991 0.773469" quat="0.00319829 0.159689 -0.121594 -0.979645" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0864121 0.0371037 0.001" pos="0.0368888 -0.27056 0.696505" quat="0.632275 0.160098 -0.553739 0.517658" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0717789 0.02965 0.001" pos="-0.111621 -0.539013 0.880559" quat="0.496062 -0.276751 -0.291603 -0.76961" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0958415 0.0333459 0.001" pos="-0.0718682 -0.55508 0.859538" quat="0.766184 0.45225 -0.43058 0.151767" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124506 0.0445296 0.001" pos="-0.20791 -0.330049 0.618631" quat="0.363333 -0.201837 0.262276 0.870898" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0663126 0.0281632 0.001" pos="-0.0873045 -0.542242 0.87846" quat="0.656116 -0.167697 -0.385948 -0.626445" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0609597 0.0267425 0.001" pos="0.0327952 -0.302365 0.678629" quat="0.596151 0.320864 -0.490995 0.548247" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0988874 0.0382521 0.001" pos="0.33289 -0.459802 0.642406" quat="0.922652 -0.33797 0.0350503 -0.182378" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0963322 0.0356968 0.001" pos="-0.111136 -0.45897 0.731758" quat="0.332837 -0.371877 -0.22874 -0.835826" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0831942 0.0321237 0.001" pos="0.0321381 -0.916167 0.517566" quat="0.656046 0.248838 0.399438 -0.590028" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0538901 0.0211702 0.001" pos="0.0595838 -0.285204 0.532794" quat="0.653118 -0.144948 0.420912 0.612585" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108114 0.0428288 0.001" pos="0.10077 -0.907645 0.667894" quat="0.85683 0.0202381 -0.371826 -0.356622" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0839113 0.03161 0.001" pos="-0.323915 -0.51222 0.664533" quat="0.290389 -0.241294 -0.0757799 0.922881" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.114457 0.0365689 0.001" pos="-0.141904 -0.393812 0.829159" quat="0.544955 -0.00550282 -0.0571689 0.836496" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0699184 0.0303421 0.001" pos="-0.0853222 -0.439697 0.740339" quat="0.346772 -0.517189 -0.0878478 -0.777526" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0933527 0.0405248 0.001" pos="-0.186502 -0.48421 0.721466" quat="0.388096 -0.205617 0.177311 -0.880718" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0488983 0.0189321 0.001" pos="-0.134826 -0.37426 0.642746" quat="0.319896 -0.299841 -0.024783 0.898414" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0609717 0.0252893 0.001" pos="0.224882 -0.350025 0.60718" quat="0.708548 0.0683013 0.292497 0.638545" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0575352 0.0247035 0.001" pos="0.130479 -0.297743 0.545658" quat="0.941825 -0.0333495 0.302173 0.143332" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0560813 0.0208236 0.001" pos="0.112585 -0.29791 0.61327" quat="0.464175 -0.434419 -0.151347 0.756912" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0498045 0.021919 0.001" pos="-0.318341 -0.65393 0.655343" quat="0.289406 0.198306 0.231999 -0.907246" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0676768 0.0283891 0.001" pos="-0.169955 -0.503912 0.797383" quat="0.116948 0.144845 0.0323852 0.981985" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.12041 0.0482861 0.001" pos="-0.227485 -0.496533 0.881598" quat="0.845247 0.271134 -0.353922 0.294588" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.121849 0.0416111 0.001" pos="-0.433108 -0.516605 0.731652" quat="0.125853 -0.156838 0.2807 0.938494" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.122134 0.0384091 0.001" pos="0.167178 -0.34119 0.689134" quat="0.949929 -0.229714 -0.204459 -0.0553345" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0559417 0.0178792 0.001" pos="-0.109551 -0.463787 0.618943" quat="0.271161 0.0727789 0.217345 -0.934845" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.096405 0.0316382 0.001" pos="-0.156587 -0.31262 0.618649" quat="0.304451 -0.32944 0.0170014 0.893583" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0513283 0.0206988 0.001" pos="0.0560429 -0.894815 0.550161" quat="0.789202 -0.157384 0.500307 -0.319506" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.107759 0.0431251 0.001" pos="-0.399194 -0.60746 0.786153" quat="0.202404 0.22777 0.141559 0.941868" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0863204 0.0336863 0.001" pos="0.272041 -0.728512 0.538476" quat="0.898145 -0.354306 0.090311 0.244228" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.106707 0.0331042 0.001" pos="-0.0970116 -0.38818 0.832014" quat="0.64428 0.22459 0.238989 0.690903" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.103526 0.0381976 0.001" pos="0.00885637 -0.57572 0.780373" quat="0.922847 0.295549 -0.203068 -0.1406" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0666231 0.0265643 0.001" pos="-0.36195 -0.619381 0.753968" quat="0.23165 0.110212 -0.120367 0.959012" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0767819 0.0246804 0.001" pos="-0.122513 -0.434508 0.788651" quat="0.575918 0.0562147 0.045952 0.814277" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.096722 0.0294795 0.001" pos="-0.0162021 -0.229299 0.591529" quat="0.403311 0.156567 0.496439 0.752579" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0728161 0.029103 0.001" pos="0.0858902 -0.759443 0.639414" quat="0.227434 -0.473443 -0.150182 -0.837598" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.119662 0.0387432 0.001" pos="-0.180659 -0.581274 0.870668" quat="0.923171 -0.0948427 -0.365439 -0.0722097" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0649491 0.0247769 0.001" pos="-0.179158 -0.418985 0.650956" quat="0.185744 0.173934 0.456464 -0.852577" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.116491 0.0498034 0.001" pos="-0.281586 -0.694646 0.789916" quat="0.439437 -0.521843 -0.0824811 -0.726479" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119871 0.05 0.001" pos="0.108284 -0.293495 0.705543" quat="0.686381 0.426867 -0.384891 0.445562" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.114977 0.0395664 0.001" pos="0.157154 -0.756468 0.703384" quat="0.740619 0.22087 -0.604616 0.192717" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.113219 0.0471243 0.001" pos="-0.0583448 -0.252167 0.672108" quat="0.766423 -0.165357 0.00324841 0.620679" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0552457 0.0174156 0.001" pos="0.0280166 -0.899388 0.539896" quat="0.466334 0.493857 0.12024 -0.724003" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0792249 0.0279744 0.001" pos="-0.212541 -0.571004 0.792691" quat="0.858065 0.166034 -0.348663 0.338513" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.114305 0.0352949 0.001" pos="-0.0327093 -0.370605 0.788738" quat="0.82623 0.060827 0.176615 0.531461" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.085034 0.0313903 0.001" pos="0.0414839 -0.222961 0.701551" quat="0.600183 0.0768558 -0.606131 0.516216" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0506677 0.0223791 0.001" pos="0.064538 -0.2456 0.572082" quat="0.771358 -0.249753 0.332882 0.481477" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101363 0.0339243 0.001" pos="-0.0166939 -0.29893 0.657546" quat="0.682138 -0.484573 -0.296495 0.460399" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0441349 0.0187408 0.001" pos="0.270028 -0.473702 0.600497" quat="0.938269 -0.189683 -0.0186491 -0.28866" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0821285 0.0265992 0.001" pos="0.0881636 -0.256442 0.612117" quat="0.851358 -0.105037 0.0595338 0.510502" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0506937 0.0217095 0.001" pos="0.105028 -0.305948 0.618415" quat="0.371909 -0.469765 -0.329354 0.729747" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0946554 0.037562 0.001" pos="0.0777774 -0.265408 0.618748" quat="0.530695 -0.0681525 0.1485 0.831665" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.116443 0.043775 0.001" pos="0.130364 -0.92948 0.57657" quat="0.912747 -0.0494995 0.0851263 -0.396481" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0982398 0.0388229 0.001" pos="-0.105279 -0.605221 0.891629" quat="0.611332 -0.227575 -0.134976 -0.745831" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.112378 0.0389124 0.001" pos="0.0200262 -0.441721 0.76105" quat="0.960703 0.0157563 0.0601361 0.270528" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0611641 0.0228981 0.001" pos="-0.156815 -0.37245 0.672422" quat="0.0423074 -0.138153 -0.0116793 0.989438" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0514543 0.0171002 0.001" pos="0.128268 -0.258428 0.595152" quat="0.938479 -0.253765 0.166283 0.164955" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0625244 0.0219968 0.001" pos="0.131383 -0.334621 0.733059" quat="0.528791 0.461542 -0.462459 0.541748" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0995909 0.036231 0.001" pos="-0.180873 -0.558337 0.874257" quat="0.286385 -0.134541 -0.354859 -0.879748" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.113124 0.0408766 0.001" pos="-0.197481 -0.621607 0.864821" quat="0.901436 0.037949 -0.384261 -0.195744" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0835385 0.0314954 0.001" pos="0.0060169 -0.22703 0.709098" quat="0.305944 0.452153 -0.132084 0.827351" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113583 0.0400111 0.001" pos="0.233175 -0.452041 0.730898" quat="0.924948 -0.0454292 -0.166353 -0.338725" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0992659 0.039628 0.001" pos="-0.329185 -0.514162 0.704072" quat="0.574375 0.0326852 -0.0439211 0.81676" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0570761 0.0252753 0.001" pos="0.0990962 -0.357921 0.743233" quat="0.136885 0.439213 -0.0242684 0.887562" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.12164 0.0463175 0.001" pos="-0.110098 -0.418562 0.827735" quat="0.750159 0.139002 -0.191663 0.617417" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.110418 0.0336201 0.001" pos="-0.0738018 -0.89735 0.54149" quat="0.197486 0.193037 0.246623 -0.928931" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124655 0.05 0.001" pos="-0.375687 -0.737518 0.679801" quat="0.45944 0.0778247 0.0722239 -0.88184" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0863596 0.0336554 0.001" pos="-0.208356 -0.421767 0.651562" quat="0.136649 0.212674 0.160129 -0.954178" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.105339 0.0398431 0.001" pos="0.0292641 -0.521227 0.829903" quat="0.983553 0.0612176 -0.141533 -0.0940468" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0948344 0.0385481 0.001" pos="0.0192308 -0.497575 0.848007" quat="0.971873 -0.215829 -0.086429 0.0375665" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.106491 0.0401172 0.001" pos="-0.176621 -0.658962 0.785705" quat="0.864377 -0.0593262 -0.448658 -0.219176" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0664275 0.0269741 0.001" pos="0.196639 -0.852279 0.61034" quat="0.683903 0.0257283 -0.3222 -0.654066" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.119491 0.0453831 0.001" pos="0.268421 -0.774372 0.467905" quat="0.560362 0.706802 0.241096 -0.358188" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103649 0.0375712 0.001" pos="0.292744 -0.718542 0.60677" quat="0.899476 0.343166 -0.0504178 0.26578" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0416348 0.0152172 0.001" pos="0.00638133 -0.364641 0.668289" quat="0.190298 -0.382418 0.131668 -0.894543" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.112762 0.0498685 0.001" pos="0.0409521 -0.925719 0.709826" quat="0.620752 -0.384445 -0.330217 -0.598186" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.092489 0.0348879 0.001" pos="0.000434324 -0.187825 0.637447" quat="0.384452 -0.148723 -0.473817 0.778188" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0759918 0.031276 0.001" pos="-0.351399 -0.653028 0.636124" quat="-0.0085643 0.355004 -0.508041 -0.784725" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0777593 0.0331298 0.001" pos="-0.231007 -0.664651 0.731456" quat="0.712747 -0.161368 -0.166637 -0.661955" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0807859 0.0294021 0.001" pos="0.102624 -0.269446 0.509703" quat="0.786177 -0.186546 0.41458 0.418628" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0728245 0.023174 0.001" pos="0.152746 -0.324194 0.568038" quat="0.925552 -0.366113 0.0608126 0.0749438" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0801221 0.0288064 0.001" pos="0.0757344 -0.281286 0.696904" quat="0.354511 0.275342 0.089607 0.889089" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0959232 0.0317026 0.001" pos="-0.183541 -0.431433 0.812875" quat="0.58264 0.15495 0.0901421 0.792714" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0955532 0.0373724 0.001" pos="-0.111852 -0.460593 0.865619" quat="0.654613 0.508658 -0.0386634 0.557902" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0740905 0.0329203 0.001" pos="-0.0405234 -0.331399 0.744773" quat="0.875115 0.00527187 -0.394712 0.279907" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0401493 0.015 0.001" pos="-0.327525 -0.596254 0.772784" quat="0.223126 -0.0273869 0.323278 -0.919215" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.112504 0.0439259 0.001" pos="0.0375319 -0.287406 0.684785" quat="0.443788 -0.0212688 -0.446528 0.776668" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.118036 0.0369634 0.001" pos="-0.386267 -0.606361 0.603707" quat="0.145847 -0.313139 0.242438 0.906585" material="leaf"/>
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
    <body name="avocado" pos="0.00582518 -0.340499 0.574015" quat="0.998086 0.0114096 0.060778 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191688 0.0191688 0.0227572" pos="0 0 -0.000765785" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0183674 0.0183674 0.0225159" pos="0 0 0.00100706" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0215229 -0.00187422 0.00144471 0.0517616" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00187422 0.00144471 0.0517616 -0.00749687 0.00577884 0.0820003" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00749687 0.00577884 0.0820003 -0.016868 0.0130024 0.112239" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0380046 -0.00817528 0.562618" xyaxes="-0.995345 0.0963809 0 0.0032879 0.0339548 0.999418" fovy="69.4"/>
  </worldbody>
</mujoco>
