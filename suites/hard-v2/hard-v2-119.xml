<mujoco model="hard-v2-119">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.360724" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.360724 0.133007 -0.607862 0.568701" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.133007 -0.607862 0.568701 0.312599 -0.609974 0.654108" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.312599 -0.609974 0.654108 0.45981 -0.575508 0.656815" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.312599 -0.609974 0.654108 0.392165 -0.578959 0.772824" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.312599 -0.609974 0.654108 0.405458 -0.673791 0.705827" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.133007 -0.607862 0.568701 0.244917 -0.570305 0.738182" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.244917 -0.570305 0.738182 0.316271 -0.465932 0.838122" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.244917 -0.570305 0.738182 0.256008 -0.558679 0.866492" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.133007 -0.607862 0.568701 0.291013 -0.588944 0.695407" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.291013 -0.588944 0.695407 0.329698 -0.553187 0.808718" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.291013 -0.588944 0.695407 0.396161 -0.512469 0.768561" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.291013 -0.588944 0.695407 0.447865 -0.596656 0.736919" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.360724 0.0040911 -0.449927 0.5488" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0040911 -0.449927 0.5488 0.051546 -0.417119 0.655801" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.051546 -0.417119 0.655801 0.0927894 -0.369657 0.698329" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.051546 -0.417119 0.655801 0.0509124 -0.378396 0.720234" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.051546 -0.417119 0.655801 0.0895522 -0.372568 0.703319" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0040911 -0.449927 0.5488 0.0800337 -0.377589 0.662677" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0800337 -0.377589 0.662677 0.0960431 -0.365559 0.756452" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0800337 -0.377589 0.662677 0.0881805 -0.324678 0.701178" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0800337 -0.377589 0.662677 0.0924481 -0.325274 0.701974" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0040911 -0.449927 0.5488 0.0257777 -0.354962 0.615557" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0257777 -0.354962 0.615557 0.00554953 -0.312056 0.657624" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0257777 -0.354962 0.615557 0.0596883 -0.321151 0.687845" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.360724 -0.0582833 -0.589124 0.597958" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0582833 -0.589124 0.597958 -0.0204284 -0.622816 0.760832" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0204284 -0.622816 0.760832 -0.00456582 -0.588775 0.876527" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0204284 -0.622816 0.760832 0.0594865 -0.638504 0.869799" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0582833 -0.589124 0.597958 -0.161438 -0.540211 0.756381" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.161438 -0.540211 0.756381 -0.192883 -0.471029 0.851317" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.161438 -0.540211 0.756381 -0.207969 -0.466452 0.834781" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0582833 -0.589124 0.597958 -0.171768 -0.575515 0.708098" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.171768 -0.575515 0.708098 -0.199446 -0.547188 0.812008" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.171768 -0.575515 0.708098 -0.225365 -0.604696 0.788787" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.171768 -0.575515 0.708098 -0.205201 -0.523622 0.808243" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.0450917 -0.335705 0.656729 0.0472735 -0.347098 0.661035" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0942883 0.0313701 0.001" pos="0.496923 -0.616976 0.72454" quat="0.95625 -0.0635866 -0.107131 0.2647" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0688909 0.024622 0.001" pos="-0.304786 -0.608628 0.762058" quat="0.0414237 0.15787 0.10883 -0.98057" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0786808 0.0288242 0.001" pos="0.373264 -0.652857 0.81739" quat="0.45899 -0.504019 0.0684682 -0.728427" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0451943 0.0173893 0.001" pos="-0.165821 -0.498898 0.824688" quat="0.880209 0.0673513 -0.0842985 0.462159" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0440446 0.0152138 0.001" pos="-0.130155 -0.539695 0.815377" quat="0.894388 0.0156146 -0.440825 -0.0741649" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.106357 0.0437175 0.001" pos="0.129348 -0.229738 0.648874" quat="0.853789 0.240926 0.289489 0.359436" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0569352 0.0186199 0.001" pos="0.477905 -0.661451 0.745514" quat="0.817863 0.199736 -0.195852 -0.50284" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0974553 0.0414233 0.001" pos="0.513061 -0.546376 0.739567" quat="0.847344 0.293758 -0.335855 0.287952" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0877882 0.028771 0.001" pos="0.452743 -0.651136 0.743161" quat="0.940719 0.0615521 -0.0176099 -0.33309" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.103775 0.0414239 0.001" pos="-0.211467 -0.610818 0.882687" quat="0.521989 -0.429764 -0.0930209 -0.730874" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0549679 0.0224547 0.001" pos="0.0496184 -0.337599 0.748903" quat="0.322377 0.332717 -0.101901 0.880334" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.104636 0.0331492 0.001" pos="0.0352405 -0.220832 0.594436" quat="0.732834 -0.232772 0.0650901 0.63603" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0956663 0.0344335 0.001" pos="0.109153 -0.735465 0.854543" quat="0.854952 0.00699765 0.0658929 -0.514456" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.106035 0.0467733 0.001" pos="0.359793 -0.416475 0.832686" quat="0.45167 0.381782 0.0907747 0.801247" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0454202 0.015706 0.001" pos="0.134895 -0.327059 0.739423" quat="0.939489 -0.0627786 -0.333984 -0.043291" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0762019 0.0272613 0.001" pos="0.473991 -0.575152 0.724364" quat="0.7808 -0.464473 -0.388354 -0.154263" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.049497 0.0179725 0.001" pos="-0.150917 -0.506463 0.877041" quat="0.868078 -0.0270995 -0.472089 -0.151126" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0750223 0.0311343 0.001" pos="0.177296 -0.523732 0.892638" quat="0.24783 0.0378655 -0.457301 0.853242" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0999116 0.0373895 0.001" pos="0.077341 -0.509882 0.866889" quat="0.923922 -0.0690001 0.0014857 0.376305" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0988593 0.0401428 0.001" pos="-0.167325 -0.558818 0.866026" quat="0.803169 0.22611 -0.438135 0.334413" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.101935 0.0381638 0.001" pos="0.240582 -0.467004 0.911118" quat="0.13965 0.48475 -0.0223942 0.863142" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0598483 0.0227278 0.001" pos="0.00327305 -0.521437 0.849509" quat="0.756776 0.00912041 0.0494643 0.651736" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.113412 0.0389035 0.001" pos="0.204883 -0.556771 0.821487" quat="-0.0130445 0.307812 0.23668 0.921447" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.112038 0.0370988 0.001" pos="0.510851 -0.613647 0.743685" quat="0.942394 0.281106 0.0720682 -0.166369" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.115414 0.0410837 0.001" pos="0.00526614 -0.441374 0.804285" quat="0.351192 -0.191928 -0.166591 -0.901152" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0544373 0.0169751 0.001" pos="0.235914 -0.622566 0.871864" quat="0.539323 -0.276888 0.0725565 -0.791959" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102797 0.0424892 0.001" pos="-0.320217 -0.537508 0.785712" quat="0.272397 0.101987 0.31541 0.90328" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0422341 0.0173026 0.001" pos="0.0301375 -0.626211 0.916099" quat="0.248899 0.443903 -0.229996 0.829519" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0413075 0.0163179 0.001" pos="0.357354 -0.489914 0.866156" quat="0.737282 0.576517 -0.352094 0.0085937" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0424887 0.0154394 0.001" pos="0.000277123 -0.337603 0.704812" quat="0.312569 -0.574092 -0.119121 -0.747348" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0927274 0.0416226 0.001" pos="0.391485 -0.442274 0.771621" quat="0.947694 0.0380102 0.258446 0.183403" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0783778 0.0256807 0.001" pos="0.473271 -0.546279 0.671193" quat="0.885166 -0.0855482 0.319698 0.327042" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0980481 0.043051 0.001" pos="-0.106486 -0.320151 0.67037" quat="0.0514888 -0.0427686 -0.306096 -0.949645" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0886089 0.0316139 0.001" pos="-0.184779 -0.689585 0.743333" quat="0.725147 -0.0855591 0.0451549 -0.681764" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0804069 0.0349332 0.001" pos="0.0101914 -0.301108 0.673999" quat="0.337959 0.0131088 0.0443627 0.940023" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108212 0.0486583 0.001" pos="0.195396 -0.434753 0.779308" quat="0.890859 -0.330982 0.0114136 -0.31095" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0658286 0.029193 0.001" pos="0.502037 -0.614363 0.698643" quat="0.912569 0.188626 -0.320743 -0.169592" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0435195 0.0164832 0.001" pos="0.479076 -0.628335 0.698881" quat="0.851528 -0.203883 0.432952 -0.214206" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0643694 0.021901 0.001" pos="-0.284513 -0.526589 0.808661" quat="0.0143083 -0.0123179 0.540183 -0.841336" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0814309 0.030502 0.001" pos="-0.0671183 -0.349915 0.700709" quat="0.280851 -0.159444 -0.468705 -0.822202" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0575708 0.0174235 0.001" pos="0.0111676 -0.330469 0.68768" quat="0.46354 -0.100302 0.0224098 0.880095" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.115433 0.0469947 0.001" pos="-0.00324164 -0.610796 0.980751" quat="0.114228 0.496479 0.0159876 0.860352" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0734732 0.025653 0.001" pos="-0.16716 -0.463116 0.913209" quat="0.854735 -0.00727203 -0.518713 0.0176432" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0420629 0.0166338 0.001" pos="0.0158099 -0.334471 0.710509" quat="0.432374 0.0739965 0.339476 0.832066" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0733781 0.0238251 0.001" pos="0.0953793 -0.409381 0.76603" quat="0.690316 -0.354768 -0.469711 -0.420685" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11958 0.0445149 0.001" pos="-0.315407 -0.526799 0.730569" quat="0.118068 -0.0361188 0.238931 0.963155" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0927833 0.028275 0.001" pos="-0.00791262 -0.348185 0.761769" quat="0.235457 -0.394399 -0.252585 -0.851593" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0578781 0.0193708 0.001" pos="-0.0548542 -0.289349 0.627651" quat="0.20758 -0.165886 0.0723537 0.961331" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0512439 0.0218345 0.001" pos="0.322262 -0.604467 0.84999" quat="0.647826 0.155557 -0.590287 -0.455725" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0807362 0.0242771 0.001" pos="0.384414 -0.429287 0.784948" quat="0.923129 -0.142499 0.234039 0.269726" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0489965 0.0206828 0.001" pos="0.480167 -0.557957 0.600069" quat="0.705015 -0.431112 0.367166 0.426948" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.074678 0.0258185 0.001" pos="0.317818 -0.395326 0.787378" quat="0.6316 -0.371836 -0.0157782 0.680126" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0894424 0.0316596 0.001" pos="0.0660252 -0.235036 0.634727" quat="0.873574 0.0503512 0.0960512 0.474454" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0484542 0.0204933 0.001" pos="0.411279 -0.551084 0.711798" quat="0.928546 0.0232509 0.185049 0.320965" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0637753 0.0245335 0.001" pos="0.471473 -0.628179 0.688507" quat="0.932671 -0.0205677 -0.215143 -0.288817" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0852929 0.036537 0.001" pos="-0.189295 -0.391743 0.777554" quat="0.708858 -0.188089 0.0924661 0.673493" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.077376 0.0298061 0.001" pos="0.0418801 -0.444684 0.731217" quat="0.335883 -0.394626 0.279915 -0.808146" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0698746 0.0226664 0.001" pos="0.485885 -0.495573 0.64523" quat="0.808443 0.00533866 0.088263 0.581895" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0801168 0.0322139 0.001" pos="0.442475 -0.62973 0.70279" quat="0.91828 0.330841 0.016943 -0.216841" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.06954 0.0283065 0.001" pos="0.435053 -0.66459 0.758178" quat="0.832435 -0.057931 -0.201863 -0.512784" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0630188 0.0197129 0.001" pos="0.318763 -0.440547 0.761877" quat="0.70241 -0.413389 0.0608123 0.576222" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0917741 0.0389472 0.001" pos="0.481985 -0.619469 0.756753" quat="0.905853 -0.194399 -0.309282 0.214441" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0893438 0.0339855 0.001" pos="0.0331636 -0.546954 0.893964" quat="0.60422 0.357786 -0.0397684 0.710863" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0476447 0.0152439 0.001" pos="0.0134699 -0.255738 0.631358" quat="0.690781 -0.293321 0.0230273 0.660495" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0709626 0.022631 0.001" pos="-0.123839 -0.532287 0.821092" quat="0.941394 -0.119224 -0.314407 0.0266718" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.117906 0.0462537 0.001" pos="0.0276658 -0.196904 0.598963" quat="0.681039 -0.333667 -0.0197549 0.651507" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.101109 0.0362506 0.001" pos="-0.314369 -0.531357 0.807171" quat="0.0704347 -0.0121071 0.125597 0.989504" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0741694 0.0277278 0.001" pos="-0.152088 -0.392569 0.839876" quat="0.83876 -0.158841 -0.0220569 0.52035" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11882 0.05 0.001" pos="0.199947 -0.420121 0.656941" quat="0.987664 0.112083 0.0542748 -0.0949257" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0864211 0.0379679 0.001" pos="-0.204132 -0.545268 0.86638" quat="0.696922 0.32948 -0.307719 0.55772" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0771217 0.0286711 0.001" pos="0.101174 -0.341666 0.788126" quat="0.756478 0.0452941 -0.650496 -0.0504495" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0896465 0.0288191 0.001" pos="0.0579274 -0.397883 0.753609" quat="0.653628 -0.295016 -0.263469 -0.645228" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0406176 0.0155207 0.001" pos="-0.0351601 -0.542605 0.881584" quat="0.468817 -0.0718954 -0.227405 0.850487" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.045124 0.0189263 0.001" pos="0.0545425 -0.34444 0.729189" quat="0.425676 0.256984 -0.261708 0.827205" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0434065 0.0188596 0.001" pos="0.425958 -0.624346 0.773612" quat="0.897645 0.141503 -0.130665 -0.396404" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.09752 0.0372692 0.001" pos="0.00122755 -0.633288 0.965921" quat="0.257638 0.41802 -0.416218 0.765275" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.115177 0.0403667 0.001" pos="0.453844 -0.463317 0.66932" quat="0.771918 0.434868 0.461598 0.0442702" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.112292 0.0452258 0.001" pos="-0.0507236 -0.302127 0.712715" quat="0.310481 -0.0661735 -0.105725 0.942361" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103083 0.037445 0.001" pos="0.0258478 -0.450403 0.810403" quat="0.626773 0.0320183 -0.632358 -0.454152" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.117396 0.0453757 0.001" pos="-0.196898 -0.391102 0.729626" quat="0.653717 0.130977 0.472219 0.576635" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0936746 0.0294305 0.001" pos="0.3238 -0.445678 0.777654" quat="0.596531 0.0509047 -0.227787 0.767901" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0784303 0.0237717 0.001" pos="-0.0656144 -0.520426 0.88086" quat="0.387895 0.168709 0.216956 0.879775" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0719594 0.0217894 0.001" pos="-0.065035 -0.338496 0.700665" quat="0.0830114 -0.29409 0.252193 -0.918161" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.123331 0.0415765 0.001" pos="0.5143 -0.480936 0.715284" quat="0.875442 -0.0135001 0.0739676 0.477439" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0525174 0.0230645 0.001" pos="0.0508019 -0.623954 0.863647" quat="0.77633 0.582005 -0.229564 -0.0766939" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105953 0.0388192 0.001" pos="0.417023 -0.484073 0.786624" quat="0.9802 0.15766 0.119567 0.00746395" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124943 0.0495331 0.001" pos="0.344142 -0.474239 0.876442" quat="0.237872 0.588643 0.0299574 0.772023" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0984451 0.0427933 0.001" pos="0.136697 -0.428333 0.762276" quat="0.93485 0.0560151 -0.316502 -0.15081" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.116589 0.0473387 0.001" pos="-0.216244 -0.416812 0.806055" quat="0.654704 0.0868067 0.132541 0.739094" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0949541 0.0342738 0.001" pos="-0.140525 -0.438749 0.917083" quat="0.875003 -0.202638 -0.437596 0.042629" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0749951 0.0297689 0.001" pos="-0.253193 -0.519618 0.889058" quat="0.312838 -0.217048 -0.243992 -0.891903" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.122035 0.05 0.001" pos="0.442704 -0.45132 0.66281" quat="0.859557 -0.0985542 0.343261 0.365542" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0994424 0.0339105 0.001" pos="0.469816 -0.660926 0.655511" quat="0.864871 0.125601 0.304904 -0.378492" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0486627 0.0211531 0.001" pos="0.15713 -0.354624 0.751581" quat="0.958004 -0.269656 -0.0492703 0.0841856" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0615701 0.0202377 0.001" pos="0.135083 -0.333739 0.683347" quat="0.99022 0.108566 0.0203208 -0.0852388" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0787776 0.0352578 0.001" pos="-0.301236 -0.467477 0.825062" quat="0.00129745 0.0521621 -0.0800058 -0.995428" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104647 0.04526 0.001" pos="-0.135935 -0.560268 0.898658" quat="0.881896 -0.108246 -0.401082 -0.22288" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.106035 0.0351257 0.001" pos="-0.171262 -0.423619 0.757415" quat="0.7585 -0.132622 -0.0214314 0.637676" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0786675 0.0280507 0.001" pos="0.254147 -0.425571 0.8903" quat="0.346231 0.259793 -0.226591 0.872518" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0863094 0.0326374 0.001" pos="0.429688 -0.540792 0.798137" quat="0.99407 0.0728926 0.0567424 0.0573792" material="leaf"/>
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
    <body name="avocado" pos="0.0404344 -0.35439 0.576499" quat="0.986651 0.0732522 0.145445 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221831 0.0221831 0.0242541" pos="0 0 -0.00692824" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158534 0.0158534 0.0220712" pos="0 0 0.00911112" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291823 -0.0019508 0.00217551 0.0464418" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0019508 0.00217551 0.0464418 -0.00780322 0.00870203 0.0637012" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00780322 0.00870203 0.0637012 -0.0175572 0.0195796 0.0809607" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0317182 0.0151336 0.602957" xyaxes="-0.997684 -0.0680242 0 0.00865906 -0.126999 0.991865" fovy="69.4"/>
  </worldbody>
</mujoco>
