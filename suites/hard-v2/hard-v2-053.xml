<mujoco model="hard-v2-053">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.350992" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.350992 0.0259066 -0.430709 0.513981" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0259066 -0.430709 0.513981 0.0860759 -0.356599 0.585791" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0860759 -0.356599 0.585791 0.133948 -0.323457 0.638846" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0860759 -0.356599 0.585791 0.150213 -0.304783 0.618739" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0259066 -0.430709 0.513981 -0.0152716 -0.31914 0.583219" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0152716 -0.31914 0.583219 -0.0228385 -0.274502 0.657198" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0152716 -0.31914 0.583219 -0.0518229 -0.249424 0.593539" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.350992 -0.0393829 -0.533622 0.495006" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0393829 -0.533622 0.495006 -0.0311262 -0.532742 0.594926" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0311262 -0.532742 0.594926 -0.0153264 -0.517057 0.657216" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0311262 -0.532742 0.594926 -0.0267072 -0.547326 0.657144" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0311262 -0.532742 0.594926 -0.015319 -0.500496 0.64615" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0393829 -0.533622 0.495006 -0.11639 -0.481543 0.56244" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.11639 -0.481543 0.56244 -0.184507 -0.471151 0.616559" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.11639 -0.481543 0.56244 -0.177768 -0.425561 0.587273" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0393829 -0.533622 0.495006 -0.106729 -0.490428 0.575661" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.106729 -0.490428 0.575661 -0.178512 -0.482543 0.608744" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.106729 -0.490428 0.575661 -0.125253 -0.461323 0.637888" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.350992 -0.0163178 -0.637799 0.546265" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0163178 -0.637799 0.546265 -0.115713 -0.696387 0.664673" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.115713 -0.696387 0.664673 -0.22423 -0.691866 0.737855" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.115713 -0.696387 0.664673 -0.188818 -0.777922 0.704436" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0163178 -0.637799 0.546265 -0.0715136 -0.671662 0.708615" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0715136 -0.671662 0.708615 -0.0537703 -0.666941 0.835193" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0715136 -0.671662 0.708615 -0.143766 -0.720225 0.781039" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0715136 -0.671662 0.708615 -0.120379 -0.658315 0.810855" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0163178 -0.637799 0.546265 0.0262849 -0.768212 0.631984" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0262849 -0.768212 0.631984 -0.00732693 -0.860501 0.6871" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0262849 -0.768212 0.631984 0.0719195 -0.870789 0.669643" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.350992 0.0901622 -0.50961 0.630246" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0901622 -0.50961 0.630246 0.219584 -0.560826 0.788524" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.219584 -0.560826 0.788524 0.308061 -0.611169 0.870128" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.219584 -0.560826 0.788524 0.26419 -0.648236 0.890034" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.219584 -0.560826 0.788524 0.251435 -0.636437 0.912336" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0901622 -0.50961 0.630246 0.233661 -0.427963 0.775751" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.233661 -0.427963 0.775751 0.375707 -0.421702 0.857607" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.233661 -0.427963 0.775751 0.371287 -0.406587 0.846075" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.233661 -0.427963 0.775751 0.268438 -0.344552 0.84271" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0901622 -0.50961 0.630246 0.114198 -0.539854 0.850483" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.114198 -0.539854 0.850483 0.0947798 -0.501316 0.997775" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.114198 -0.539854 0.850483 0.146771 -0.472047 0.997386" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.114198 -0.539854 0.850483 0.0962358 -0.491055 0.990147" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.139783 -0.481377 0.680561 0.0519443 -0.334634 0.684847" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.108089 0.0421065 0.001" pos="0.393089 -0.2944 0.824794" quat="0.817825 0.0231501 0.0713567 0.570556" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0935627 0.036275 0.001" pos="-0.218571 -0.717308 0.843243" quat="0.374404 -0.621195 -0.207086 -0.656547" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.114315 0.0418497 0.001" pos="-0.0206703 -0.399896 0.679672" quat="0.904631 -0.286921 -0.25222 0.188955" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117575 0.0373655 0.001" pos="0.0704487 -0.376946 0.972339" quat="0.351429 -0.524039 -0.6269 0.457031" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0688825 0.0236589 0.001" pos="0.0130375 -0.896618 0.703145" quat="0.414248 -0.231189 -0.149355 -0.86755" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.114951 0.0487924 0.001" pos="0.0144717 -0.557799 0.852479" quat="0.873193 0.0164345 -0.0684654 0.482261" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.090708 0.028644 0.001" pos="0.0551754 -0.442764 0.638509" quat="0.859996 0.320841 0.19111 0.347772" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118899 0.0362646 0.001" pos="-0.0204904 -0.42553 0.98691" quat="0.223512 -0.119029 -0.41204 0.87527" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0996991 0.0445337 0.001" pos="0.234279 -0.371958 0.622187" quat="0.928628 -0.305874 0.114128 -0.176257" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0428268 0.0184309 0.001" pos="0.382346 -0.352894 0.864476" quat="0.764353 0.106711 -0.121007 0.624287" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0838132 0.0345094 0.001" pos="0.189863 -0.514873 0.999971" quat="0.94208 -0.260754 -0.197688 -0.07357" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0960485 0.0371727 0.001" pos="0.152276 -0.363142 0.976382" quat="0.683174 0.240947 0.348251 0.594928" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0863171 0.0274447 0.001" pos="0.322158 -0.33133 0.823831" quat="0.777704 -0.245849 -0.266317 0.513624" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0456016 0.0180042 0.001" pos="-0.162805 -0.418018 0.620201" quat="0.424274 -0.0649134 0.160853 0.888766" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0870385 0.0266645 0.001" pos="-0.0706273 -0.71655 0.878274" quat="0.798471 -0.325936 -0.229597 -0.451103" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0844259 0.0355159 0.001" pos="0.199513 -0.6938 0.84333" quat="0.555147 -0.0407381 0.187634 -0.809287" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0865494 0.0316278 0.001" pos="0.449619 -0.449811 0.794234" quat="0.927712 0.0785368 0.319637 -0.176109" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0542671 0.0237729 0.001" pos="0.372518 -0.468303 0.821756" quat="0.836818 0.312451 -0.127649 -0.431063" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0444936 0.015 0.001" pos="0.367793 -0.39815 0.794697" quat="0.874589 -0.279501 0.232061 0.321126" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0715242 0.0272949 0.001" pos="0.382252 -0.455363 0.909646" quat="0.683114 -0.400432 -0.261964 -0.551711" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0443209 0.015 0.001" pos="-0.106873 -0.407129 0.628363" quat="0.693702 0.399871 0.335139 0.49655" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.110997 0.0380473 0.001" pos="-0.0851103 -0.539354 0.724686" quat="0.734192 -0.333908 -0.27011 -0.525841" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0818628 0.0298081 0.001" pos="0.020804 -0.938271 0.631239" quat="0.420416 0.286745 -0.151265 -0.847435" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0458768 0.0151935 0.001" pos="0.191153 -0.335249 0.621684" quat="0.94584 0.274273 0.110086 -0.134319" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.121922 0.05 0.001" pos="0.216333 -0.524818 1.03382" quat="0.963259 0.0185058 -0.250914 -0.0939836" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0886869 0.0370611 0.001" pos="0.342775 -0.608542 0.874081" quat="0.995758 -0.0825369 -0.0401859 -0.00623823" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0757115 0.0236675 0.001" pos="0.254011 -0.573898 0.930087" quat="0.416673 0.609361 -0.107862 0.665904" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0802911 0.0326693 0.001" pos="-0.200579 -0.644274 0.766843" quat="0.111772 -0.0860393 0.211828 0.967075" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0472507 0.0199781 0.001" pos="-0.0415073 -0.452343 0.621791" quat="0.555691 -0.13554 -0.0660686 0.817601" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0903885 0.0274086 0.001" pos="0.193728 -0.386936 0.962854" quat="0.849455 0.11133 0.195985 0.477097" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0968777 0.0297952 0.001" pos="-0.12501 -0.594478 0.678835" quat="0.241364 -0.0577768 -0.230428 -0.940908" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101303 0.0364379 0.001" pos="-0.154497 -0.81594 0.724864" quat="0.620164 -0.0748686 0.369575 -0.6879" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.05565 0.0241661 0.001" pos="-0.0351988 -0.482886 0.677554" quat="0.601021 0.293004 -0.0466063 0.742125" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.05226 0.0208721 0.001" pos="-0.0704222 -0.488372 0.682552" quat="0.204781 0.221552 -0.390942 0.869565" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105957 0.0443089 0.001" pos="0.199398 -0.526976 1.05279" quat="0.96315 -0.0693033 -0.227035 -0.126466" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0437795 0.0162882 0.001" pos="0.133978 -0.457998 0.892328" quat="0.68775 -0.306121 -0.138155 0.643586" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0414686 0.0184014 0.001" pos="-0.258332 -0.663614 0.705514" quat="0.124318 -0.368909 -0.404487 0.827552" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102241 0.0394444 0.001" pos="0.213935 -0.340837 0.70676" quat="0.886936 -0.0372078 -0.42527 -0.17637" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0835943 0.0373698 0.001" pos="0.313115 -0.697346 0.831798" quat="0.766058 -0.0413029 0.210657 -0.605865" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.122376 0.0386088 0.001" pos="0.399208 -0.45478 0.724974" quat="0.87718 0.316356 0.282643 -0.224915" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0692816 0.0222864 0.001" pos="0.213747 -0.297959 0.808552" quat="0.465872 -0.121405 -0.0257215 0.876107" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0919823 0.0369326 0.001" pos="0.0514715 -0.435065 0.95137" quat="0.314474 0.154741 0.159369 0.92291" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.109028 0.0466863 0.001" pos="0.0573562 -0.401014 0.934124" quat="0.564006 0.0183848 0.0690227 0.822675" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.118246 0.0442006 0.001" pos="0.397234 -0.338149 0.826803" quat="0.996461 -0.0535024 0.0327598 0.0559411" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0524495 0.0171632 0.001" pos="0.0308128 -0.490331 0.987487" quat="0.0270689 0.0633766 0.101153 0.992481" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0674339 0.0202935 0.001" pos="-0.0543107 -0.472663 0.665483" quat="0.548262 0.214274 -0.13879 0.796388" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.110066 0.0452122 0.001" pos="-0.118629 -0.535365 0.833698" quat="0.672949 0.232675 0.104368 0.694342" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.066812 0.0235511 0.001" pos="0.30907 -0.677969 0.830337" quat="0.683433 -0.371698 0.456765 -0.431423" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0478627 0.0162901 0.001" pos="-0.248297 -0.768908 0.686198" quat="0.11868 -0.113241 0.33809 0.926707" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0470993 0.0190119 0.001" pos="0.0423461 -0.463009 0.984041" quat="0.245441 -0.0297262 -0.0743407 0.9661" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.099812 0.0415613 0.001" pos="-0.109436 -0.444606 0.66814" quat="0.308826 0.0908954 -0.178192 0.929845" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106887 0.0337704 0.001" pos="-0.304471 -0.649308 0.66125" quat="0.223736 -0.283578 0.109089 0.926081" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0445718 0.0190606 0.001" pos="0.130297 -0.877152 0.659623" quat="0.994203 0.0391776 0.0823447 -0.056958" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.107617 0.0455663 0.001" pos="-0.132287 -0.749214 0.881033" quat="0.37691 -0.194346 -0.0292101 -0.905161" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0718386 0.0284031 0.001" pos="0.144115 -0.536865 1.05238" quat="0.60473 -0.355031 -0.169568 -0.692461" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0433079 0.0177859 0.001" pos="-0.0533514 -0.883704 0.659839" quat="0.21845 0.240025 0.0314177 -0.945347" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0574155 0.0235367 0.001" pos="0.0833404 -0.45253 1.02636" quat="0.00745534 0.248956 0.516775 0.81909" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0662638 0.0271395 0.001" pos="-0.239606 -0.425895 0.577574" quat="0.369148 -0.15722 0.278084 0.872743" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0601003 0.0188106 0.001" pos="0.213835 -0.603304 0.965111" quat="0.398331 0.318969 -0.362339 0.779937" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0845546 0.0350868 0.001" pos="0.312241 -0.696396 0.82246" quat="0.887603 -0.0450934 0.276476 -0.365636" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0918839 0.0292083 0.001" pos="0.360595 -0.364555 0.893021" quat="0.953938 0.145289 -0.255726 -0.0591433" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0976506 0.040944 0.001" pos="0.226778 -0.571607 0.998182" quat="0.477693 0.411069 -0.207566 0.748163" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107887 0.0473038 0.001" pos="0.0768529 -0.592626 0.687107" quat="0.889796 -0.288655 -0.0222429 -0.35277" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.120111 0.0386218 0.001" pos="-0.240964 -0.566628 0.753134" quat="0.585997 -0.123351 -0.340522 0.72487" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.118657 0.0396495 0.001" pos="0.100576 -0.91454 0.661628" quat="0.901857 0.179949 -0.0765385 -0.385246" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.046527 0.0204626 0.001" pos="0.219098 -0.653437 0.927478" quat="0.148487 -0.363747 -0.142589 -0.908464" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0932644 0.0317461 0.001" pos="0.0116857 -0.613599 0.687206" quat="0.759109 -0.262264 -0.0839809 -0.589846" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0528947 0.0233706 0.001" pos="0.284811 -0.627934 0.930508" quat="0.0576497 -0.580885 0.144984 -0.798892" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0575087 0.0202109 0.001" pos="-0.234206 -0.487933 0.57049" quat="0.190325 0.22622 0.298931 -0.907326" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0560092 0.0232095 0.001" pos="0.212786 -0.335312 0.616363" quat="0.964957 -0.162901 0.0422322 -0.201339" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.120418 0.05 0.001" pos="0.0248745 -0.589087 1.04372" quat="0.471311 -0.0956855 -0.342002 -0.807307" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.12388 0.0459545 0.001" pos="-0.244958 -0.650782 0.759338" quat="0.0306762 -0.106491 -0.0696428 0.991397" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.106152 0.0464191 0.001" pos="0.0900301 -0.532629 0.663722" quat="0.98765 -0.108525 -0.108592 0.0312785" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100258 0.0425536 0.001" pos="-0.0284759 -0.858647 0.800386" quat="0.297788 0.565311 -0.347331 0.686373" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0615508 0.020603 0.001" pos="-0.103002 -0.72072 0.848583" quat="0.428996 -0.090256 -0.2509 -0.863056" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0597554 0.0229245 0.001" pos="0.0243136 -0.511607 0.981885" quat="-0.00209997 -0.0737737 0.334509 -0.939498" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0982365 0.0351504 0.001" pos="0.0473153 -0.951595 0.647876" quat="0.728698 0.458556 -0.078567 -0.502546" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0463817 0.017119 0.001" pos="0.289035 -0.663814 0.856218" quat="0.639838 -0.242757 0.258078 -0.681962" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120121 0.05 0.001" pos="-0.119185 -0.841511 0.750605" quat="0.127155 0.237382 -0.342917 0.899939" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123544 0.047655 0.001" pos="0.146199 -0.70255 0.849396" quat="0.411228 -0.114422 0.211051 -0.87935" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0542298 0.0188322 0.001" pos="-0.0848246 -0.60596 0.769656" quat="0.592506 0.0939467 -0.0885259 0.795156" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0803454 0.027037 0.001" pos="-0.204422 -0.657662 0.819736" quat="0.152837 0.398186 0.547655 0.719835" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0745638 0.0236946 0.001" pos="-0.157149 -0.526798 0.688674" quat="0.502808 -0.255797 -0.178372 -0.806186" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0501875 0.0206439 0.001" pos="0.107626 -0.513278 1.02156" quat="0.353944 -0.333294 -0.186474 -0.853736" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.101189 0.0420005 0.001" pos="0.383361 -0.57151 0.798828" quat="0.97496 -0.0501078 0.187034 0.109364" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0511011 0.0217345 0.001" pos="0.354063 -0.353717 0.810935" quat="0.79198 -0.256494 -0.0516342 0.551645" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0934896 0.0356669 0.001" pos="0.0686901 -0.286162 0.706241" quat="0.469518 0.212625 -0.504678 0.692563" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0609484 0.0219008 0.001" pos="0.324412 -0.352891 0.785409" quat="0.81129 0.224623 0.292171 0.453861" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0662545 0.0244011 0.001" pos="-0.0228346 -0.592862 0.847745" quat="0.757147 -0.342186 -0.310656 0.46166" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0573312 0.0213304 0.001" pos="-0.0147573 -0.72401 0.812663" quat="0.839255 -0.316734 0.0537346 -0.438683" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0531894 0.0196848 0.001" pos="0.293891 -0.566099 0.836084" quat="0.962291 -0.17916 -0.176522 0.103626" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.10992 0.0464568 0.001" pos="-0.252418 -0.457032 0.673161" quat="0.127134 -0.384694 -0.0618674 -0.912151" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0864885 0.0379042 0.001" pos="0.0154336 -0.8747 0.784979" quat="0.721932 0.301577 -0.603176 0.155066" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.054226 0.0201063 0.001" pos="-0.195833 -0.731878 0.739907" quat="0.280716 0.0915499 0.723639 -0.623829" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.103075 0.0364367 0.001" pos="0.369636 -0.383401 0.820699" quat="0.948111 0.315253 -0.0381608 0.0156593" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0805163 0.0330981 0.001" pos="0.201323 -0.711942 0.892924" quat="0.496737 0.0836687 -0.0662394 -0.861316" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0838074 0.0358418 0.001" pos="0.32637 -0.329415 0.861107" quat="0.527934 0.544053 0.202458 0.619922" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.108422 0.043304 0.001" pos="-0.143781 -0.872842 0.656095" quat="0.736296 0.269751 -0.0112384 -0.620465" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0571733 0.0211812 0.001" pos="-0.062271 -0.608423 0.655184" quat="0.484806 -0.149267 0.180163 -0.842748" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.114118 0.0345371 0.001" pos="-0.0721893 -0.408158 0.631696" quat="0.566371 -0.0119531 -0.128894 0.813921" material="leaf"/>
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
    <body name="avocado" pos="0.0277205 -0.347756 0.565828" quat="0.999711 0.0118692 0.0208857 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212161 0.0212161 0.0294401" pos="0 0 -0.00627358" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164298 0.0164298 0.0274635" pos="0 0 0.00825018" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0337137 0.00213766 0.00177275 0.0623366" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00213766 0.00177275 0.0623366 0.00855065 0.00709102 0.0909596" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00855065 0.00709102 0.0909596 0.019239 0.0159548 0.119583" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0595855 -0.0738896 0.531192" xyaxes="-0.986451 0.164057 0 0.0201889 0.121393 0.992399" fovy="69.4"/>
  </worldbody>
</mujoco>
