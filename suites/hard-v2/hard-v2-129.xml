<mujoco model="hard-v2-129">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.343313" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.343313 -0.0527367 -0.601458 0.531739" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0527367 -0.601458 0.531739 -0.149738 -0.705264 0.627794" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.149738 -0.705264 0.627794 -0.226878 -0.712276 0.704297" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.149738 -0.705264 0.627794 -0.236614 -0.717081 0.7137" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.149738 -0.705264 0.627794 -0.244892 -0.722377 0.719189" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0527367 -0.601458 0.531739 -0.181481 -0.685356 0.600643" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.181481 -0.685356 0.600643 -0.276868 -0.73314 0.595558" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.181481 -0.685356 0.600643 -0.310073 -0.711223 0.627293" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.181481 -0.685356 0.600643 -0.252086 -0.778384 0.610459" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0527367 -0.601458 0.531739 -0.183254 -0.610341 0.642094" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.183254 -0.610341 0.642094 -0.280314 -0.637678 0.674535" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.183254 -0.610341 0.642094 -0.293702 -0.607138 0.663023" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.183254 -0.610341 0.642094 -0.277 -0.582444 0.684596" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.343313 0.0543686 -0.556472 0.503042" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0543686 -0.556472 0.503042 0.143108 -0.647799 0.559159" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.143108 -0.647799 0.559159 0.167998 -0.706827 0.628243" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.143108 -0.647799 0.559159 0.203153 -0.709944 0.549393" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0543686 -0.556472 0.503042 0.0476714 -0.587432 0.60538" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0476714 -0.587432 0.60538 0.0427978 -0.56137 0.670707" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0476714 -0.587432 0.60538 0.0408229 -0.617092 0.667883" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0476714 -0.587432 0.60538 0.064582 -0.575468 0.672874" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0543686 -0.556472 0.503042 0.0332752 -0.619307 0.616222" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0332752 -0.619307 0.616222 -0.0147253 -0.623313 0.703795" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0332752 -0.619307 0.616222 0.0168586 -0.617775 0.694601" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0332752 -0.619307 0.616222 0.070231 -0.649483 0.688053" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.343313 0.0854138 -0.516754 0.504959" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0854138 -0.516754 0.504959 0.102507 -0.48758 0.614873" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.102507 -0.48758 0.614873 0.141418 -0.478232 0.697209" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.102507 -0.48758 0.614873 0.125867 -0.427412 0.666404" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.102507 -0.48758 0.614873 0.136495 -0.44093 0.663863" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0854138 -0.516754 0.504959 0.155425 -0.559609 0.577542" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.155425 -0.559609 0.577542 0.202279 -0.61434 0.607705" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.155425 -0.559609 0.577542 0.181351 -0.581681 0.650362" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.155425 -0.559609 0.577542 0.207802 -0.614169 0.618875" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.343313 0.0275804 -0.408901 0.607009" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0275804 -0.408901 0.607009 0.0875452 -0.270494 0.696737" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0275804 -0.408901 0.607009 0.0378096 -0.423391 0.82444" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0378096 -0.423391 0.82444 0.0398115 -0.375523 0.938848" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0378096 -0.423391 0.82444 -0.0105033 -0.384395 0.949469" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0378096 -0.423391 0.82444 0.0984877 -0.407297 0.96618" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0275804 -0.408901 0.607009 -0.0020232 -0.267173 0.697184" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.343313 -0.0768028 -0.519856 0.557637" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.0768028 -0.519856 0.557637 -0.148205 -0.42389 0.657176" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.148205 -0.42389 0.657176 -0.15257 -0.34836 0.723875" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="-0.148205 -0.42389 0.657176 -0.197381 -0.327809 0.691155" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="-0.0768028 -0.519856 0.557637 -0.16443 -0.436415 0.683047" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="-0.16443 -0.436415 0.683047 -0.230715 -0.42386 0.767545" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="-0.16443 -0.436415 0.683047 -0.172979 -0.344726 0.78198" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0299417 -0.412246 0.657201 0.018738 -0.357915 0.661349" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0966348 0.0405812 0.001" pos="-0.221982 -0.60983 0.722425" quat="0.633801 0.0300852 -0.280632 0.720164" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0786645 0.0251898 0.001" pos="-0.304881 -0.689898 0.660736" quat="0.142142 -0.229691 -0.0772944 0.959721" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0403804 0.0173895 0.001" pos="-0.270404 -0.655076 0.644129" quat="0.483245 0.079573 0.0249951 -0.871503" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0703892 0.0256225 0.001" pos="-0.0404454 -0.553516 0.678786" quat="-0.0263808 0.0969235 0.779413 0.618406" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0981135 0.0309256 0.001" pos="0.170625 -0.475035 0.910747" quat="0.957231 0.0498579 -0.00266368 -0.284985" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0586328 0.0199848 0.001" pos="-0.297647 -0.415097 0.738133" quat="0.14585 -0.15565 0.43666 0.873973" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.121665 0.0397875 0.001" pos="0.256091 -0.688686 0.506463" quat="0.834849 -0.00348491 0.444941 -0.324104" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0596127 0.0210298 0.001" pos="-0.301947 -0.524022 0.648078" quat="0.533019 -0.158331 0.199315 0.806905" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0734428 0.0247332 0.001" pos="-0.33718 -0.681137 0.575536" quat="0.258835 -0.146122 -0.0850186 0.951013" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0891527 0.0271982 0.001" pos="-0.0474751 -0.407168 0.986044" quat="0.121731 -0.257196 0.141918 -0.948099" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0617716 0.0255257 0.001" pos="-0.247948 -0.49468 0.773139" quat="0.55781 -0.0775261 -0.11288 -0.818594" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.109914 0.0382177 0.001" pos="0.00850123 -0.364142 1.0413" quat="0.127627 0.351449 0.159726 0.913609" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10703 0.0386419 0.001" pos="0.082107 -0.294589 0.915046" quat="0.719696 -0.180992 -0.247961 0.622732" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0453537 0.0150786 0.001" pos="-0.221581 -0.696047 0.768236" quat="0.77785 -0.139614 -0.60166 0.116031" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108236 0.0353073 0.001" pos="0.170229 -0.731165 0.609527" quat="0.588876 0.0279745 0.0260529 -0.807319" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.048376 0.0200178 0.001" pos="-0.055291 -0.574631 0.702762" quat="0.417771 0.073672 0.176159 0.888261" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0769446 0.0260204 0.001" pos="0.0370185 -0.636878 0.717669" quat="0.615248 -0.292625 -0.172913 -0.711296" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0528767 0.0170188 0.001" pos="0.04949 -0.511837 0.617349" quat="0.724319 0.0190205 0.110858 0.680229" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112395 0.041693 0.001" pos="-0.0355567 -0.275127 0.819828" quat="0.187792 -0.577167 -0.196468 -0.770073" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0701223 0.0239478 0.001" pos="-0.173323 -0.26128 0.643818" quat="0.800048 0.0352449 0.368353 0.472225" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.064506 0.02866 0.001" pos="0.256312 -0.559601 0.646499" quat="0.990836 0.0353207 -0.00368755 0.130315" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0699775 0.0310214 0.001" pos="0.0977052 -0.371907 0.644925" quat="0.548522 -0.0984554 -0.0476176 0.828952" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118729 0.0379625 0.001" pos="-0.00269739 -0.599884 0.781105" quat="0.438649 0.255224 -0.533293 0.676791" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0562966 0.0186291 0.001" pos="-0.331205 -0.663484 0.640619" quat="0.484151 0.0509366 0.236041 -0.841004" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.117248 0.0450311 0.001" pos="-0.342084 -0.697612 0.641033" quat="-0.0314118 -0.25189 -0.33333 0.907996" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.121401 0.0457481 0.001" pos="0.159244 -0.194181 0.610267" quat="0.747798 -0.453977 0.136778 0.464752" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0572353 0.018798 0.001" pos="-0.192835 -0.767228 0.729023" quat="0.702636 -0.309874 -0.180047 -0.614706" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124006 0.0497969 0.001" pos="0.166148 -0.667727 0.698929" quat="0.938818 -0.262676 -0.0632159 -0.213603" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.111015 0.0474071 0.001" pos="0.176224 -0.630355 0.680856" quat="0.927209 -0.298325 0.0138399 -0.22604" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0464794 0.0197487 0.001" pos="-0.317324 -0.65854 0.675322" quat="0.366198 -0.335269 0.400275 -0.770243" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0995732 0.0393322 0.001" pos="-0.249816 -0.587548 0.775987" quat="0.0058057 0.644088 0.0526767 0.763113" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119766 0.05 0.001" pos="-0.369483 -0.781886 0.529114" quat="0.439038 0.294663 0.295691 -0.795604" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.11557 0.0348544 0.001" pos="0.0356774 -0.563641 0.771537" quat="0.624915 0.11093 -0.519292 0.572286" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0573766 0.0175768 0.001" pos="0.107527 -0.637302 0.675353" quat="0.928623 0.301328 -0.173129 -0.129948" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.102114 0.0388519 0.001" pos="0.175155 -0.818765 0.549333" quat="0.627944 -0.108332 0.137846 -0.758253" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0761007 0.0298037 0.001" pos="0.0501291 -0.414812 1.00727" quat="0.905064 -0.021717 -0.383785 -0.181923" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.057208 0.0206127 0.001" pos="-0.168416 -0.403271 0.789965" quat="0.843996 -0.161107 -0.497976 0.117198" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0991869 0.037234 0.001" pos="-0.110816 -0.275305 0.653664" quat="0.817741 0.0956958 0.336493 0.457071" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0447069 0.016327 0.001" pos="-0.116591 -0.34537 0.766181" quat="0.969556 -0.116746 -0.107293 0.1866" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0403948 0.015 0.001" pos="0.0462669 -0.406559 0.978005" quat="0.116577 0.330479 -0.224998 0.909158" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108396 0.0336882 0.001" pos="-0.102809 -0.272171 0.682403" quat="0.744357 0.486748 0.223012 0.399092" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102966 0.0442973 0.001" pos="0.0959411 -0.792945 0.607455" quat="0.45207 0.0892975 -0.0885384 -0.883074" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.116906 0.0367911 0.001" pos="0.0693065 -0.248641 0.580485" quat="0.801628 -0.24763 0.136616 0.526695" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.114472 0.0392537 0.001" pos="-0.0312672 -0.500672 0.735004" quat="0.650109 -0.0220585 -0.246222 0.718503" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0430666 0.017052 0.001" pos="-0.225197 -0.670704 0.738184" quat="0.639409 0.282 -0.196417 0.687788" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.122334 0.05 0.001" pos="0.104719 -0.184937 0.597003" quat="0.757607 -0.116221 0.347102 0.540412" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.102196 0.0412294 0.001" pos="0.131309 -0.205902 0.613737" quat="0.808195 -0.228196 0.270992 0.470436" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0548461 0.0167802 0.001" pos="-0.213597 -0.322492 0.627532" quat="0.525812 -0.0894831 0.641742 0.551074" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0897226 0.0277553 0.001" pos="0.0709068 -0.31173 0.998939" quat="0.478843 0.372859 0.258569 0.75155" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101337 0.0330231 0.001" pos="-0.308983 -0.345013 0.73357" quat="0.367439 -0.164351 -0.0174954 0.915244" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0424885 0.015 0.001" pos="-0.276672 -0.790434 0.560918" quat="0.256187 0.456267 0.199779 -0.828418" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0713645 0.0253242 0.001" pos="0.0371766 -0.316661 0.973913" quat="0.704938 0.5283 0.138403 0.452555" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0831472 0.0320791 0.001" pos="-0.300408 -0.5213 0.657787" quat="0.477201 0.201787 0.313943 0.795613" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0813983 0.0343749 0.001" pos="0.107835 -0.383192 0.594579" quat="0.659345 0.187293 0.448902 0.5733" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0770222 0.0343732 0.001" pos="-0.0240361 -0.693911 0.658212" quat="0.46868 -0.0367541 -0.0877532 -0.87823" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.116631 0.0370315 0.001" pos="0.0360992 -0.431253 0.651961" quat="0.678812 -0.117343 -0.0203567 0.72459" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.100443 0.0351263 0.001" pos="-0.279349 -0.370828 0.77603" quat="0.0508542 0.147623 -0.0219937 0.987491" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.123941 0.05 0.001" pos="-0.0224463 -0.252126 0.924651" quat="0.436664 -0.292028 -0.389087 0.756741" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.077365 0.0315302 0.001" pos="-0.0946775 -0.389368 0.919566" quat="-0.00543657 -0.0553033 -0.211236 0.975854" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.121283 0.0461019 0.001" pos="0.0491633 -0.694572 0.737293" quat="0.637026 -0.193982 -0.148369 -0.731133" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0757017 0.0238638 0.001" pos="0.0144636 -0.351259 0.716953" quat="0.323918 0.475199 -0.316481 0.754389" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0841723 0.0367466 0.001" pos="0.173801 -0.737351 0.469576" quat="0.68931 -0.0239759 0.625664 -0.364446" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0582666 0.0183933 0.001" pos="0.0788061 -0.308513 0.593245" quat="0.726898 -0.40608 0.153746 0.532054" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.092898 0.0343837 0.001" pos="0.12369 -0.668701 0.711532" quat="-0.0080724 0.563295 0.229491 0.793705" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0891567 0.0358887 0.001" pos="0.00485439 -0.260039 0.617639" quat="0.473567 -0.192424 -0.0469252 0.858199" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.100735 0.0324732 0.001" pos="-0.298006 -0.822622 0.69629" quat="0.496315 0.155586 -0.0675781 -0.851409" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0441784 0.0157386 0.001" pos="0.101114 -0.352065 0.949249" quat="0.767714 -0.110571 -0.143851 0.61457" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0526033 0.0167995 0.001" pos="-0.175902 -0.284775 0.750875" quat="0.657163 -0.215686 0.116116 0.712835" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0700035 0.0287692 0.001" pos="0.0253666 -0.210981 0.644293" quat="0.798269 -0.104077 0.27116 0.527643" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100327 0.0387638 0.001" pos="-0.0115121 -0.511774 0.662697" quat="0.535048 0.212138 0.167871 0.800338" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104311 0.0325493 0.001" pos="-0.0149808 -0.737829 0.734473" quat="0.596748 -0.370574 0.193154 -0.685025" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0581035 0.0230412 0.001" pos="0.0972422 -0.520686 0.730497" quat="0.223433 -0.441511 0.204718 -0.844533" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0694002 0.0305563 0.001" pos="-0.160982 -0.288644 0.669059" quat="0.667962 -0.0138186 0.386037 0.63609" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0628487 0.0269921 0.001" pos="0.0707828 -0.353469 0.722552" quat="0.690395 -0.361016 -0.531594 -0.33231" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0940964 0.0378956 0.001" pos="-0.332848 -0.712219 0.662107" quat="0.0123558 0.313854 0.0370608 0.948667" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0768993 0.0322265 0.001" pos="0.166535 -0.445501 0.918262" quat="0.955139 -0.225594 0.0861185 -0.171467" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0473353 0.0210023 0.001" pos="-0.00536961 -0.562746 0.685376" quat="0.645234 0.0268448 -0.186968 0.740267" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.109452 0.0449296 0.001" pos="0.150265 -0.709158 0.666933" quat="0.382822 -0.387623 0.194599 -0.815676" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0639459 0.022738 0.001" pos="-0.208564 -0.78021 0.54546" quat="0.733446 0.0197595 0.504019 -0.455667" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0929232 0.040309 0.001" pos="0.0548366 -0.753835 0.677892" quat="0.666747 0.0191159 0.00190639 -0.745037" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.055146 0.0235251 0.001" pos="0.00627436 -0.607676 0.708684" quat="0.444458 -0.205229 -0.219371 -0.843928" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.12265 0.0427465 0.001" pos="0.135064 -0.800307 0.539225" quat="0.605445 0.254899 -0.0178401 -0.753754" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.060106 0.021111 0.001" pos="-0.349638 -0.661742 0.66116" quat="0.387871 0.214702 -0.110294 0.889547" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.124166 0.05 0.001" pos="-0.0629337 -0.471173 0.663451" quat="0.332948 0.0962861 0.332005 0.877295" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0636112 0.0212604 0.001" pos="-0.274418 -0.733935 0.652732" quat="0.149604 -0.400157 0.0933878 -0.899317" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.103878 0.0404035 0.001" pos="-0.25674 -0.629196 0.79205" quat="0.60192 0.296408 -0.151709 0.725823" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.120024 0.0481311 0.001" pos="-0.21474 -0.59485 0.718795" quat="0.567651 0.234874 -0.0685683 0.786069" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0736074 0.0226594 0.001" pos="0.279482 -0.682915 0.538757" quat="0.991967 -0.0441761 0.0651498 0.0990227" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0625923 0.0250177 0.001" pos="0.146944 -0.285756 0.655577" quat="0.984844 0.0205393 0.138392 0.102506" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0913662 0.0361669 0.001" pos="-0.318157 -0.729975 0.530234" quat="0.321041 0.38198 0.330397 -0.801163" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.121963 0.0450972 0.001" pos="0.0264839 -0.513562 0.945281" quat="0.672205 -0.0689283 -0.420412 -0.605511" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0795093 0.026838 0.001" pos="0.177523 -0.357606 0.951476" quat="0.887681 0.360775 0.178512 0.223601" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0638165 0.0209835 0.001" pos="0.198778 -0.687297 0.590894" quat="0.661857 0.0685348 0.193542 -0.720964" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0521944 0.0170594 0.001" pos="-0.237387 -0.836398 0.641012" quat="0.735888 0.260463 -0.45906 -0.424137" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0462558 0.0155311 0.001" pos="0.23834 -0.706295 0.499384" quat="0.858584 -0.223708 0.436739 0.148482" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.101301 0.037613 0.001" pos="0.141994 -0.315806 0.911524" quat="0.877689 -0.0670556 -0.00219374 0.474511" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.101742 0.036952 0.001" pos="0.0787153 -0.573675 0.73875" quat="0.886427 -0.0450732 -0.410856 0.208358" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0949797 0.0394673 0.001" pos="0.144418 -0.386873 0.955707" quat="0.900213 0.407984 -0.146146 0.0424975" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0614474 0.0185398 0.001" pos="-0.332555 -0.565625 0.611922" quat="0.301993 -0.3933 -0.0238081 0.868072" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0709907 0.0290051 0.001" pos="0.161953 -0.415825 0.902675" quat="0.930141 0.358297 0.0674158 -0.0437735" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0723011 0.024686 0.001" pos="-0.0415227 -0.316735 0.908486" quat="0.507175 -0.0947009 0.0163839 0.856468" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.114456 0.0403122 0.001" pos="-0.33843 -0.659293 0.614588" quat="0.271276 0.223019 -0.00598414 -0.936288" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0836862 0.0275118 0.001" pos="0.132629 -0.719084 0.656413" quat="0.861262 -0.272714 0.287002 -0.318567" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0740102 0.0227996 0.001" pos="-0.253071 -0.636427 0.693779" quat="0.496296 0.0725159 0.0409442 0.86415" material="leaf"/>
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
    <body name="avocado" pos="0.0143187 -0.369809 0.550018" quat="0.996043 -0.0605972 -0.0650103 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194069 0.0194069 0.0313153" pos="0 0 -0.00115902" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0185174 0.0185174 0.0309502" pos="0 0 0.00152419" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0304744 0.00209929 -0.000177508 0.057128" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00209929 -0.000177508 0.057128 0.00839717 -0.000710032 0.0837817" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00839717 -0.000710032 0.0837817 0.0188936 -0.00159757 0.110435" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0338675 0.0210253 0.599612" xyaxes="-0.997153 0.0754065 0 -0.0139118 -0.183965 0.982834" fovy="69.4"/>
  </worldbody>
</mujoco>
