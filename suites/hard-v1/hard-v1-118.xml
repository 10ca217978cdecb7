<mujoco model="hard-v1-118">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.31524" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.31524 0.106321 -0.515906 0.467581" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.106321 -0.515906 0.467581 0.162111 -0.440367 0.524579" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.162111 -0.440367 0.524579 0.237893 -0.41179 0.556611" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.162111 -0.440367 0.524579 0.224374 -0.42005 0.567262" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.106321 -0.515906 0.467581 0.220758 -0.543896 0.523488" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.220758 -0.543896 0.523488 0.275472 -0.535808 0.599681" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.220758 -0.543896 0.523488 0.293433 -0.521235 0.543842" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.106321 -0.515906 0.467581 0.166492 -0.438366 0.565766" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.166492 -0.438366 0.565766 0.209765 -0.418908 0.655164" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.166492 -0.438366 0.565766 0.172246 -0.359717 0.609119" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.166492 -0.438366 0.565766 0.234482 -0.371015 0.594251" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.31524 -0.0358795 -0.451396 0.514253" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0358795 -0.451396 0.514253 -0.0551762 -0.339806 0.602209" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0551762 -0.339806 0.602209 -0.0275202 -0.26276 0.66429" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0551762 -0.339806 0.602209 -0.10568 -0.297111 0.691669" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0551762 -0.339806 0.602209 -0.0385394 -0.272581 0.673123" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0358795 -0.451396 0.514253 -0.124055 -0.402921 0.603594" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.124055 -0.402921 0.603594 -0.163756 -0.335101 0.62555" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.124055 -0.402921 0.603594 -0.193488 -0.377136 0.638126" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.124055 -0.402921 0.603594 -0.171507 -0.342681 0.638256" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0358795 -0.451396 0.514253 -0.125714 -0.437492 0.617477" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.125714 -0.437492 0.617477 -0.169174 -0.366346 0.67434" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.125714 -0.437492 0.617477 -0.145975 -0.411016 0.70184" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.31524 -0.0305182 -0.569118 0.475165" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0305182 -0.569118 0.475165 -0.00848036 -0.65719 0.570106" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.00848036 -0.65719 0.570106 -0.0481101 -0.707408 0.631269" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.00848036 -0.65719 0.570106 0.00699717 -0.669523 0.669175" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.00848036 -0.65719 0.570106 -0.0423157 -0.70745 0.640227" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0305182 -0.569118 0.475165 -0.126164 -0.555949 0.532146" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.126164 -0.555949 0.532146 -0.175173 -0.515858 0.555711" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.126164 -0.555949 0.532146 -0.180842 -0.570645 0.583488" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0305182 -0.569118 0.475165 -0.133638 -0.536265 0.538722" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.133638 -0.536265 0.538722 -0.173263 -0.49663 0.597247" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.133638 -0.536265 0.538722 -0.195245 -0.531656 0.607574" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.133638 -0.536265 0.538722 -0.193861 -0.489269 0.565036" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.01 -0.5 0.31524 0.00911127 -0.391386 0.639661" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0795934 0.0251767 0.001" pos="-0.130149 -0.296922 0.632938" quat="0.791497 0.170345 0.300978 0.503913" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0854223 0.033744 0.001" pos="-0.114931 -0.295967 0.556276" quat="0.780331 0.132144 0.432442 0.43199" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.117982 0.0451139 0.001" pos="-0.0959972 -0.153852 0.630612" quat="0.433085 -0.234456 -0.169731 0.853615" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0730408 0.0324923 0.001" pos="-0.231357 -0.494302 0.644534" quat="0.182527 -0.503723 -0.236925 -0.81044" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.115918 0.0457536 0.001" pos="-0.306771 -0.546969 0.595578" quat="0.233866 -0.105273 -0.0704357 -0.963983" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0544772 0.0176967 0.001" pos="-0.179817 -0.421731 0.573316" quat="0.742966 0.221515 0.105469 0.622743" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0817352 0.0342215 0.001" pos="-0.276839 -0.570029 0.572536" quat="0.215392 0.17852 0.0460031 -0.958969" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.096341 0.042705 0.001" pos="-0.241228 -0.384416 0.656319" quat="0.174457 -0.0393395 -0.0110536 0.983817" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0935078 0.0371667 0.001" pos="-0.158195 -0.209535 0.654973" quat="0.503035 0.0704896 0.439921 0.740579" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.101763 0.0440056 0.001" pos="-0.0974204 -0.279416 0.740884" quat="-0.223008 0.441563 0.481643 0.723402" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.101826 0.0386808 0.001" pos="-0.230755 -0.332866 0.714827" quat="0.0758791 0.433563 -0.0578547 0.896057" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.103618 0.042221 0.001" pos="-0.264795 -0.319628 0.568713" quat="0.087797 -0.314746 -0.0454107 0.944015" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.106417 0.0421998 0.001" pos="-0.258705 -0.366924 0.692362" quat="0.108993 -0.15457 -0.665657 0.721893" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0719064 0.0279568 0.001" pos="-0.0786806 -0.20318 0.636341" quat="0.405658 -0.251437 -0.248463 0.842904" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.083999 0.0374169 0.001" pos="-0.237484 -0.564025 0.599466" quat="0.218711 -0.21194 0.273174 -0.912482" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0864738 0.0378012 0.001" pos="-0.274107 -0.584385 0.574003" quat="0.298596 0.108236 0.176849 -0.931585" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0585934 0.0187008 0.001" pos="-0.048576 -0.285712 0.729241" quat="0.788782 0.459978 -0.264334 0.310436" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.124189 0.0440347 0.001" pos="0.27109 -0.519258 0.602688" quat="0.892187 0.0688915 -0.297224 -0.333038" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.104245 0.0462953 0.001" pos="-0.0230566 -0.658598 0.747287" quat="0.748538 0.142991 -0.528166 0.374547" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.099936 0.035277 0.001" pos="-0.153516 -0.286863 0.546969" quat="0.681289 0.00790716 0.467154 0.563515" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121331 0.05 0.001" pos="0.184182 -0.26054 0.516342" quat="0.667885 -0.312579 0.208838 0.642348" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0963264 0.0300709 0.001" pos="-0.149373 -0.724824 0.616351" quat="0.103015 0.0834369 0.227403 -0.964735" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104566 0.0356501 0.001" pos="0.315629 -0.640409 0.576188" quat="0.857004 0.171458 -0.13465 -0.466922" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0631624 0.0214414 0.001" pos="-0.148893 -0.273901 0.612047" quat="0.784818 -0.129745 0.103862 0.597025" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.100348 0.0406507 0.001" pos="-0.125896 -0.220366 0.630728" quat="0.39204 0.0158733 0.15092 0.907345" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.046599 0.015 0.001" pos="-0.153226 -0.463828 0.729671" quat="0.631806 0.176725 -0.567452 -0.497582" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118472 0.0485443 0.001" pos="0.228147 -0.290653 0.640746" quat="0.747822 -0.183515 -0.146613 0.620958" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0753283 0.0229456 0.001" pos="-0.0887985 -0.200186 0.653321" quat="0.464839 0.0756449 0.366401 0.802467" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119613 0.0448894 0.001" pos="-0.023905 -0.387127 0.739345" quat="0.94149 0.217854 -0.195834 0.16669" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.107933 0.0455953 0.001" pos="-0.124752 -0.252745 0.583176" quat="0.766604 -0.184581 0.0802213 0.609765" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121297 0.0497979 0.001" pos="-0.0762947 -0.171023 0.586066" quat="0.581437 -0.125811 0.198258 0.778972" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119889 0.0489539 0.001" pos="-0.242254 -0.407097 0.780141" quat="0.136718 -0.458717 0.0684078 -0.875333" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0658949 0.0262813 0.001" pos="0.3501 -0.525099 0.570355" quat="0.975596 0.0973452 0.190663 0.0488198" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0746647 0.0265249 0.001" pos="0.350165 -0.528819 0.474823" quat="0.901261 -0.0639551 0.428212 -0.0165377" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.116743 0.0363378 0.001" pos="-0.109524 -0.160992 0.647708" quat="0.416995 0.122014 0.388663 0.812507" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0704242 0.0220224 0.001" pos="-0.129753 -0.289728 0.57021" quat="0.70248 -0.361577 0.0901085 0.606353" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10542 0.0322967 0.001" pos="-0.235498 -0.301949 0.59917" quat="0.185311 -0.42689 -0.29494 0.834527" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0618912 0.0248708 0.001" pos="-0.101047 -0.232603 0.654986" quat="0.596574 -0.304573 -0.206205 0.713312" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0907464 0.0284903 0.001" pos="-0.0561381 -0.750009 0.695974" quat="0.442388 -0.0759646 -0.134744 -0.883383" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0608483 0.0242905 0.001" pos="-0.0342404 -0.309774 0.712006" quat="0.660076 -0.313541 -0.552203 -0.401328" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.102737 0.0385777 0.001" pos="-0.155167 -0.463715 0.649678" quat="0.667309 0.297375 -0.382999 0.565313" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.121041 0.0426282 0.001" pos="-0.266433 -0.503494 0.458811" quat="0.227358 -0.305532 0.414141 0.826708" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.110988 0.0489952 0.001" pos="-0.195822 -0.433134 0.467478" quat="0.613875 -0.103396 0.437188 0.649102" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.100329 0.038187 0.001" pos="-0.243734 -0.500896 0.468497" quat="-0.109807 -0.39365 -0.459077 0.788815" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.120248 0.0484491 0.001" pos="-0.20051 -0.383551 0.485841" quat="0.419972 -0.524029 -0.213589 0.709505" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.109618 0.041727 0.001" pos="0.23552 -0.271523 0.519218" quat="0.310162 -0.63872 -0.320522 0.626978" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.052167 0.0198771 0.001" pos="-0.233648 -0.483324 0.585718" quat="0.410089 -0.0997084 0.0790174 0.903129" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0788654 0.0250555 0.001" pos="-0.129369 -0.209603 0.667343" quat="0.610883 -0.025181 0.180357 0.770493" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.104959 0.0459548 0.001" pos="0.198621 -0.261912 0.6289" quat="0.591616 0.0227101 -0.214289 0.776888" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0592923 0.0180145 0.001" pos="0.155958 -0.381177 0.682356" quat="0.410566 0.108321 -0.452306 0.784297" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0841319 0.0294827 0.001" pos="0.239455 -0.324526 0.649024" quat="0.693485 0.410892 0.334089 0.488499" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.110267 0.0475088 0.001" pos="0.102278 -0.731657 0.616719" quat="0.956396 -0.0375687 -0.00925975 -0.2895" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0762622 0.0333535 0.001" pos="-0.228059 -0.372517 0.587524" quat="0.0186444 -0.138246 0.0316041 0.989718" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10536 0.0406159 0.001" pos="0.180957 -0.329824 0.498227" quat="0.710201 -0.0433717 0.391165 0.583715" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0982086 0.0303535 0.001" pos="0.236031 -0.346074 0.490616" quat="0.777084 0.24077 0.557115 0.166715" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.051181 0.0195453 0.001" pos="-0.129003 -0.291309 0.653487" quat="0.850531 0.104485 -0.208614 0.471338" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0834369 0.0335229 0.001" pos="0.312992 -0.413151 0.576175" quat="0.879629 0.45143 -0.00988408 -0.149556" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.117804 0.05 0.001" pos="0.0998206 -0.358359 0.676571" quat="0.365956 0.21193 -0.237546 0.87449" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0420833 0.0161149 0.001" pos="-0.226004 -0.368629 0.669471" quat="0.0121058 0.0455737 -0.177646 -0.982964" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.120573 0.0461202 0.001" pos="-0.212688 -0.382535 0.538265" quat="0.585868 -0.0532792 0.280859 0.758313" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0729111 0.0262716 0.001" pos="-0.0764009 -0.681441 0.679548" quat="0.0179118 -0.215199 0.315713 -0.923956" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.122182 0.0441948 0.001" pos="-0.0314897 -0.314706 0.776834" quat="0.653159 -0.30856 -0.563248 -0.401156" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0641858 0.0278105 0.001" pos="0.0119653 -0.305815 0.717686" quat="0.883537 0.22801 -0.40295 -0.0707473" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0705635 0.030607 0.001" pos="0.00992988 -0.244793 0.590881" quat="0.875253 -0.159019 0.232734 0.393039" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.107015 0.0352461 0.001" pos="0.0915364 -0.361306 0.684741" quat="-0.00368936 0.420737 0.244648 0.873564" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0423569 0.0180344 0.001" pos="-0.227318 -0.47363 0.521152" quat="0.389199 -0.238456 0.558619 0.692537" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.111818 0.0437437 0.001" pos="-0.131587 -0.339687 0.711513" quat="-0.0503186 -0.431869 0.192124 -0.879799" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0595118 0.0179472 0.001" pos="-0.109079 -0.303549 0.639207" quat="0.868589 -0.0378959 -0.195984 0.45355" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.100125 0.041736 0.001" pos="-0.132661 -0.28522 0.610942" quat="0.735995 -0.242583 0.0636639 0.628818" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0746637 0.029262 0.001" pos="0.234429 -0.361173 0.545918" quat="0.871965 -0.327552 0.0916695 0.352114" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0589497 0.0206094 0.001" pos="-0.236787 -0.468815 0.508401" quat="0.324799 -0.3229 0.380057 0.803615" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0717559 0.0220209 0.001" pos="-0.0303337 -0.316754 0.740883" quat="0.735271 0.149894 -0.648639 -0.127184" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0806674 0.0342502 0.001" pos="-0.277338 -0.531012 0.586043" quat="0.161867 -0.193673 0.384279 -0.888043" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0483302 0.0166801 0.001" pos="0.269737 -0.458085 0.574634" quat="0.908514 -0.00494651 -0.189026 -0.372622" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.113069 0.0374622 0.001" pos="-0.266206 -0.310879 0.558116" quat="0.135328 -0.334618 0.00609584 0.932566" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0779859 0.024863 0.001" pos="0.254028 -0.378346 0.617074" quat="0.966858 0.145507 -0.148444 0.148248" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.053914 0.0171086 0.001" pos="0.0173436 -0.248488 0.646829" quat="0.953772 0.108534 0.155058 0.233444" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0783734 0.0280606 0.001" pos="-0.112606 -0.44995 0.647205" quat="0.831947 0.34322 -0.185122 0.394707" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0566515 0.0197507 0.001" pos="0.337483 -0.522481 0.487345" quat="0.881964 0.171856 0.428811 -0.0934138" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115676 0.0410481 0.001" pos="-0.28396 -0.453628 0.542721" quat="0.100417 -0.257606 -0.280401 0.919201" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.11495 0.0415416 0.001" pos="0.338256 -0.522918 0.660747" quat="0.810046 -0.211767 -0.529739 -0.135491" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.114196 0.0372944 0.001" pos="-0.189681 -0.370085 0.515345" quat="0.716352 0.0549217 0.315968 0.619667" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0638663 0.0234039 0.001" pos="0.00572545 -0.758212 0.625754" quat="0.872783 -0.0802873 -0.0451271 -0.47934" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0516984 0.0226076 0.001" pos="-0.206364 -0.478914 0.568414" quat="0.472753 -0.0319103 0.107752 0.874" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.109208 0.0390958 0.001" pos="-0.205048 -0.460352 0.611253" quat="0.519772 0.205365 -0.0509982 0.827684" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.10039 0.032473 0.001" pos="-0.201597 -0.247739 0.650715" quat="0.232825 -0.173704 0.0492416 0.955612" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.101053 0.0340994 0.001" pos="-0.13253 -0.533193 0.696557" quat="0.826415 -0.149453 -0.533821 -0.0986794" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.102848 0.0317666 0.001" pos="-0.107417 -0.234101 0.6029" quat="0.733598 0.44818 0.355264 0.367092" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0459043 0.0172289 0.001" pos="-0.0911544 -0.248679 0.69235" quat="0.221682 0.137509 -0.117674 0.958176" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0489086 0.015 0.001" pos="-0.202504 -0.521868 0.613167" quat="0.307384 -0.437815 -0.4109 -0.738237" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0566047 0.0222181 0.001" pos="0.00833396 -0.23274 0.640366" quat="0.892782 -0.200727 0.121805 0.384463" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117672 0.0397461 0.001" pos="0.196183 -0.28929 0.510996" quat="0.662499 -0.181143 0.209952 0.695847" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.100329 0.0377425 0.001" pos="0.322042 -0.409247 0.630642" quat="0.989983 -0.0818676 0.103181 0.0508378" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0806508 0.0303347 0.001" pos="-0.0602183 -0.263826 0.754172" quat="0.133407 -0.557923 -0.181026 -0.798845" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0523929 0.0223243 0.001" pos="0.000861424 -0.313463 0.6984" quat="0.909809 0.0318118 -0.382393 -0.158148" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0562968 0.0191181 0.001" pos="0.0126898 -0.707694 0.677699" quat="0.915085 0.0314245 -0.396718 -0.0651625" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0616871 0.0230752 0.001" pos="0.215988 -0.298032 0.57968" quat="0.60556 -0.112768 0.0101927 0.787703" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.114696 0.0480846 0.001" pos="-0.161304 -0.258429 0.605998" quat="0.695444 -0.191873 0.175434 0.669899" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0552092 0.0222591 0.001" pos="0.260561 -0.46682 0.662478" quat="0.927999 0.0237673 -0.065508 -0.366007" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0804975 0.0276353 0.001" pos="0.24729 -0.333713 0.639925" quat="0.841233 0.0174735 0.0776975 0.534776" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.110032 0.0334733 0.001" pos="-0.0770885 -0.360353 0.795669" quat="0.713733 0.323915 -0.616529 -0.0745371" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.109057 0.0340157 0.001" pos="-0.170809 -0.427559 0.764031" quat="0.450236 -0.446887 -0.429086 -0.643013" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0521747 0.0182997 0.001" pos="-0.222056 -0.397652 0.661893" quat="0.0488397 -0.06249 0.389514 -0.917599" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.121969 0.0448161 0.001" pos="0.122187 -0.350666 0.732787" quat="-0.30142 0.477418 0.518251 0.642366" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0740937 0.024565 0.001" pos="-0.0393158 -0.661321 0.69871" quat="0.372546 0.596675 -0.119796 0.700598" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0771102 0.0307365 0.001" pos="-0.224155 -0.302072 0.595044" quat="0.564278 0.106233 0.528742 0.62509" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0829854 0.0306916 0.001" pos="-0.16331 -0.421587 0.531764" quat="0.738747 0.121602 0.2654 0.607478" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.089144 0.0390146 0.001" pos="-0.223019 -0.441559 0.576024" quat="0.514998 -0.0259748 0.0322881 0.856189" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0827382 0.0348644 0.001" pos="-0.259855 -0.360689 0.644055" quat="-0.00211413 -0.147505 -0.368534 0.917834" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0790826 0.0351507 0.001" pos="-0.085256 -0.219778 0.64658" quat="0.684403 0.198362 0.276192 0.644953" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0744096 0.0311363 0.001" pos="-0.157034 -0.559054 0.679842" quat="0.713084 0.414706 -0.554272 0.110962" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0454841 0.015 0.001" pos="-0.00764658 -0.326156 0.670021" quat="0.862481 0.25682 -0.436017 -0.00768863" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0750804 0.0308127 0.001" pos="-0.107935 -0.6505 0.647274" quat="0.28606 0.136222 -0.237739 0.918201" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.103082 0.0369624 0.001" pos="-0.0537726 -0.364267 0.761318" quat="0.803393 -0.0516608 -0.505143 -0.311001" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.112569 0.0460109 0.001" pos="0.248652 -0.286339 0.555326" quat="0.743938 -0.0492966 -0.0450744 0.664902" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0710203 0.0238029 0.001" pos="-0.0924459 -0.20781 0.677121" quat="0.349699 -0.0180175 -0.259639 0.899985" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.105878 0.0473739 0.001" pos="-0.153866 -0.385952 0.757976" quat="0.481824 -0.261776 -0.119576 -0.82766" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0684625 0.0241203 0.001" pos="-0.0624721 -0.715823 0.614296" quat="0.395252 0.0298185 -0.416714 -0.818068" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0944767 0.0414064 0.001" pos="-0.0855012 -0.318774 0.703685" quat="0.878998 0.218916 -0.145024 0.398003" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0938195 0.0359499 0.001" pos="0.264377 -0.49805 0.587192" quat="0.81689 -0.376822 -0.0702764 -0.430996" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0797487 0.0331694 0.001" pos="-0.219469 -0.619357 0.63306" quat="0.501533 -0.343273 0.24306 -0.756009" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0951614 0.0322909 0.001" pos="0.266167 -0.322886 0.578947" quat="0.825563 0.499504 0.214222 0.151826" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.116763 0.0476926 0.001" pos="-0.0360186 -0.435699 0.763663" quat="0.749199 0.587293 -0.283303 0.116311" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0595446 0.0254163 0.001" pos="-0.122452 -0.248451 0.638741" quat="0.528469 -0.00345397 0.30389 0.792691" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.112974 0.034025 0.001" pos="-0.183118 -0.571795 0.694187" quat="0.64232 -0.150674 -0.523467 -0.53917" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0563407 0.0179256 0.001" pos="-0.198543 -0.51347 0.62231" quat="0.604555 0.102262 -0.328548 0.718409" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.084203 0.0269641 0.001" pos="-0.222248 -0.445872 0.532773" quat="0.375356 -0.227699 0.0856425 0.894386" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0733568 0.0265652 0.001" pos="-0.182627 -0.310116 0.612136" quat="0.488061 -0.382597 0.000935259 0.784484" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0864885 0.0324633 0.001" pos="0.220654 -0.519058 0.683433" quat="0.252901 0.407397 -0.307623 0.82185" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.111051 0.0406345 0.001" pos="0.0750063 -0.226688 0.649248" quat="0.976277 -0.0170781 0.0803562 0.200335" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.112353 0.0372604 0.001" pos="-0.288932 -0.393848 0.676579" quat="0.080054 -0.00661323 -0.416946 -0.905375" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.122166 0.0368092 0.001" pos="0.333442 -0.455915 0.6206" quat="0.935078 -0.326188 0.10154 -0.0944494" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0904758 0.030101 0.001" pos="0.294395 -0.369191 0.621925" quat="0.958889 0.0192865 0.129191 0.251931" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0907087 0.0325821 0.001" pos="-0.242371 -0.489333 0.574531" quat="0.402428 -0.0750562 -0.158867 0.898432" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0763124 0.0249609 0.001" pos="0.356031 -0.573159 0.505717" quat="0.897513 0.238256 0.134722 -0.345767" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.116255 0.05 0.001" pos="-0.0629042 -0.352111 0.802903" quat="0.633069 -0.512028 -0.242816 -0.527344" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.059426 0.0261974 0.001" pos="-0.10808 -0.300659 0.614216" quat="0.840562 0.229807 0.143396 0.469129" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0464485 0.0171842 0.001" pos="0.0187236 -0.280039 0.696363" quat="0.93929 -0.0960195 -0.300349 -0.135292" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.106427 0.0414112 0.001" pos="-0.237132 -0.643323 0.630388" quat="0.571856 -0.022447 -0.132506 -0.809271" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0645444 0.020513 0.001" pos="-0.0584022 -0.238023 0.693016" quat="0.842281 -0.155422 -0.229116 0.462506" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0857482 0.0384817 0.001" pos="-0.0451505 -0.348243 0.741722" quat="0.788536 -0.28012 -0.411833 -0.360746" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0895513 0.0268719 0.001" pos="0.0432717 -0.734606 0.681067" quat="0.776531 0.515673 -0.362028 -0.0040927" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0605065 0.0230516 0.001" pos="0.254566 -0.452001 0.590107" quat="0.988258 0.0194543 0.0561039 -0.140784" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0763038 0.0258528 0.001" pos="0.327547 -0.562052 0.607342" quat="0.877788 -0.0108364 -0.420054 -0.230056" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.108124 0.0426049 0.001" pos="-0.177727 -0.382951 0.796039" quat="0.367476 -0.574657 -0.307051 -0.663664" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0946541 0.0332208 0.001" pos="-0.197934 -0.270779 0.635463" quat="0.642393 -0.185039 -0.211851 0.712889" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0530524 0.0174149 0.001" pos="-0.0172076 -0.208257 0.624866" quat="0.681496 -0.333666 0.11079 0.641838" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0894332 0.0399588 0.001" pos="-0.0988317 -0.288148 0.667496" quat="0.82584 -0.207883 -0.388968 0.351394" material="leaf"/>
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
    <body name="avocado" pos="0.0118063 -0.375502 0.558427" quat="0.994389 0.0659601 -0.0827068 0">
      <geom name="avocado_body" type="ellipsoid" size="0.02231 0.02231 0.0241263" pos="0 0 -0.00573061" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0168107 0.0168107 0.0223207" pos="0 0 0.00753615" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0278569 0.00120855 -0.000562208 0.0458854" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00120855 -0.000562208 0.0458854 0.00483419 -0.00224883 0.0639138" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00483419 -0.00224883 0.0639138 0.0108769 -0.00505988 0.0819423" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0237106 -0.0219082 0.568823" xyaxes="-0.994993 -0.0999423 0 0.00292229 -0.0290934 0.999572" fovy="69.4"/>
  </worldbody>
</mujoco>
