<mujoco model="hard-v1-060">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.339295" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.339295 0.0265048 -0.462036 0.536566" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0265048 -0.462036 0.536566 0.0385687 -0.456098 0.666754" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0385687 -0.456098 0.666754 0.0244159 -0.431835 0.741466" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0385687 -0.456098 0.666754 0.00766929 -0.434822 0.742855" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0385687 -0.456098 0.666754 0.0816621 -0.460498 0.746094" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0265048 -0.462036 0.536566 -0.0287278 -0.416649 0.641773" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0287278 -0.416649 0.641773 -0.0586262 -0.34088 0.690263" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0287278 -0.416649 0.641773 -0.0502475 -0.403075 0.728758" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0265048 -0.462036 0.536566 0.0629007 -0.357355 0.647871" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0629007 -0.357355 0.647871 0.118603 -0.312343 0.739869" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0629007 -0.357355 0.647871 0.102596 -0.329263 0.730523" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0629007 -0.357355 0.647871 0.109998 -0.293885 0.700797" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.339295 -0.0778686 -0.567815 0.571824" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0778686 -0.567815 0.571824 -0.162986 -0.663251 0.704045" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.162986 -0.663251 0.704045 -0.189758 -0.780359 0.784093" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.162986 -0.663251 0.704045 -0.265754 -0.692668 0.766033" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0778686 -0.567815 0.571824 -0.117865 -0.529978 0.730994" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.117865 -0.529978 0.730994 -0.15234 -0.45171 0.823502" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.117865 -0.529978 0.730994 -0.153134 -0.470882 0.831065" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.117865 -0.529978 0.730994 -0.0960238 -0.492767 0.828428" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0778686 -0.567815 0.571824 -0.0961077 -0.690607 0.730884" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0961077 -0.690607 0.730884 -0.0924173 -0.709643 0.884494" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0961077 -0.690607 0.730884 -0.0748625 -0.7865 0.82536" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.339295 0.112826 -0.626552 0.575002" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.112826 -0.626552 0.575002 0.137574 -0.664779 0.766441" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.137574 -0.664779 0.766441 0.190922 -0.72451 0.870888" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.137574 -0.664779 0.766441 0.143164 -0.657332 0.919024" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.112826 -0.626552 0.575002 0.126016 -0.69937 0.763661" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.126016 -0.69937 0.763661 0.0988662 -0.755372 0.879729" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.126016 -0.69937 0.763661 0.106428 -0.714728 0.914875" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.126016 -0.69937 0.763661 0.108775 -0.766953 0.865385" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.112826 -0.626552 0.575002 0.241611 -0.761204 0.672296" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.241611 -0.761204 0.672296 0.279769 -0.795974 0.755387" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.241611 -0.761204 0.672296 0.267056 -0.822145 0.69807" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.241611 -0.761204 0.672296 0.266981 -0.81802 0.711089" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.00984216 -0.436318 0.737504 0.00310682 -0.37365 0.717248" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0606695 0.020774 0.001" pos="-0.224168 -0.455114 0.815123" quat="0.0878444 -0.115282 -0.334017 0.931357" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.105238 0.0421518 0.001" pos="0.259452 -0.666885 0.916329" quat="0.960114 0.256884 -0.110253 -0.00600394" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0553305 0.0197954 0.001" pos="-0.157622 -0.546571 0.828672" quat="0.441244 -0.381452 -0.0855158 -0.807765" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0402953 0.0158616 0.001" pos="0.165091 -0.290638 0.719247" quat="0.951091 0.125655 0.219498 0.17736" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.101053 0.0309043 0.001" pos="0.283031 -0.781433 0.829127" quat="0.932468 -0.165363 0.232289 -0.221813" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0999252 0.0442784 0.001" pos="-0.201809 -0.449083 0.705957" quat="0.349469 -0.174121 -0.00361912 0.92062" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0502366 0.0158955 0.001" pos="0.168901 -0.743272 0.86721" quat="0.756379 0.586658 -0.22419 0.182928" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0849066 0.0280291 0.001" pos="0.00194663 -0.503541 0.83318" quat="0.918647 -0.389593 -0.0265947 -0.0599869" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0860725 0.0335509 0.001" pos="-0.244542 -0.483991 0.800613" quat="0.0138436 -0.0168767 -0.0372338 0.999068" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0939516 0.0400932 0.001" pos="-0.0213894 -0.564798 0.841612" quat="0.911298 -0.197128 -0.124215 -0.33948" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0821865 0.0305896 0.001" pos="0.112797 -0.37729 0.709725" quat="0.83255 0.28745 0.126675 0.456275" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0457649 0.0196353 0.001" pos="-0.0337675 -0.719378 0.894861" quat="0.991038 0.0282588 -0.103375 -0.0797442" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.123477 0.05 0.001" pos="0.00785715 -0.622708 0.940368" quat="0.349563 0.139172 0.0492777 0.925207" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0689276 0.0273268 0.001" pos="0.0586252 -0.650145 0.821091" quat="0.294011 0.205837 0.259412 0.896602" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.103603 0.0408757 0.001" pos="-0.0146005 -0.627599 0.911866" quat="0.904756 -0.102796 -0.217801 0.351301" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0729666 0.0308261 0.001" pos="0.292399 -0.830277 0.779341" quat="0.724449 -0.358156 -0.485337 -0.333686" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0816097 0.0271304 0.001" pos="-0.0757219 -0.796241 0.833412" quat="0.765734 0.0880487 -0.144334 -0.620538" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0439752 0.0186578 0.001" pos="-0.0973236 -0.455469 0.81851" quat="0.866839 0.360628 -0.0348781 0.342522" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121921 0.0425244 0.001" pos="0.13387 -0.484778 0.791401" quat="0.937671 -0.0432873 -0.290608 -0.185599" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0498128 0.0203185 0.001" pos="-0.157298 -0.811247 0.741815" quat="0.822166 0.196631 0.14346 -0.514587" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0924507 0.032434 0.001" pos="-0.286253 -0.758883 0.785874" quat="-0.00726273 -0.125941 0.474791 -0.871011" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123917 0.05 0.001" pos="-0.0802453 -0.356081 0.809305" quat="0.740883 -0.0887885 0.0131305 0.66561" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.117199 0.0443434 0.001" pos="0.319135 -0.739066 0.842147" quat="0.958683 -0.256617 0.120152 -0.0252631" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.098948 0.0315499 0.001" pos="0.214476 -0.574533 0.892855" quat="0.750427 -0.507205 -0.3126 0.286154" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0658507 0.0226311 0.001" pos="0.12007 -0.721058 0.929737" quat="0.56657 0.49632 -0.172575 0.634731" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0747139 0.0298623 0.001" pos="0.075137 -0.690143 0.935268" quat="0.589355 0.131721 -0.392335 0.693817" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.104563 0.0315291 0.001" pos="0.201022 -0.779152 0.942236" quat="0.888625 0.318219 -0.247542 -0.218645" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0847143 0.0374147 0.001" pos="-0.0723043 -0.405572 0.793497" quat="0.758364 -0.254683 -0.0919421 0.592931" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.101847 0.0333671 0.001" pos="0.136765 -0.650629 0.905286" quat="0.603565 0.487447 -0.105775 0.622025" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0849863 0.0331138 0.001" pos="-0.15618 -0.383047 0.755822" quat="0.573049 -0.327749 -0.048788 0.749543" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0437512 0.0195558 0.001" pos="0.0734876 -0.75691 0.887891" quat="0.425414 -0.0625009 0.0412674 -0.901894" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0980986 0.0386087 0.001" pos="-0.0367778 -0.348981 0.703119" quat="0.455981 -0.0274337 0.0777096 0.886166" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.114375 0.0397111 0.001" pos="0.219464 -0.33632 0.66874" quat="0.970976 0.208378 0.110755 -0.0389646" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0811527 0.0279976 0.001" pos="0.159272 -0.828892 0.883428" quat="0.899053 -0.04287 -0.0195548 -0.435297" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0440062 0.015 0.001" pos="-0.118315 -0.790215 0.865107" quat="-0.0751268 -0.35518 0.276809 -0.889708" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0575096 0.022231 0.001" pos="0.0795934 -0.62562 0.83881" quat="0.288489 0.0570513 -0.250732 0.922308" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0660743 0.0287767 0.001" pos="-0.273641 -0.647105 0.825056" quat="0.49069 0.368495 -0.279088 0.73861" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0709614 0.0293135 0.001" pos="0.312831 -0.724465 0.777547" quat="0.828137 -0.231425 -0.375917 0.345425" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0832261 0.0252636 0.001" pos="0.290748 -0.714304 0.79981" quat="0.728291 0.253237 -0.218025 0.598272" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.106796 0.0406507 0.001" pos="-0.0544759 -0.276418 0.594169" quat="0.656797 -0.195169 0.283849 0.670788" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0413994 0.0174106 0.001" pos="-0.111257 -0.452034 0.784105" quat="0.64622 -0.161051 -0.117985 0.736575" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112493 0.038129 0.001" pos="-0.325427 -0.616619 0.694952" quat="0.323224 -0.082471 0.350466 0.875156" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0880536 0.0325514 0.001" pos="0.108301 -0.454861 0.796721" quat="0.905941 -0.293718 -0.231595 -0.198404" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0839766 0.0311322 0.001" pos="0.341658 -0.815218 0.654858" quat="0.972296 -0.0119264 0.186528 -0.140376" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0616447 0.0228831 0.001" pos="0.260721 -0.723458 0.845835" quat="0.981539 -0.161872 0.100684 -0.015508" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0643453 0.0212746 0.001" pos="-0.126852 -0.363435 0.701824" quat="-0.0489218 -0.144363 0.45899 -0.875268" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0799886 0.035278 0.001" pos="0.15297 -0.676004 0.935057" quat="0.512925 0.291645 -0.466919 0.658663" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0585823 0.0228001 0.001" pos="0.310064 -0.825791 0.757663" quat="0.884935 -0.0955745 -0.449332 -0.0765241" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0595629 0.024411 0.001" pos="-0.0353623 -0.467177 0.763814" quat="0.769172 -0.0905075 -0.236592 -0.586692" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0947425 0.0409658 0.001" pos="-0.309378 -0.648556 0.681031" quat="0.300205 -0.114346 0.619221 0.716497" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0671549 0.0257688 0.001" pos="0.0945775 -0.234135 0.747336" quat="0.539291 -0.250892 -0.406821 0.693336" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0560284 0.0181578 0.001" pos="0.176816 -0.281819 0.712952" quat="0.863313 -0.405562 0.0840203 0.288359" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0543245 0.0201703 0.001" pos="-0.19221 -0.502961 0.741005" quat="0.101846 -0.020517 0.34136 0.934174" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0881792 0.0353818 0.001" pos="0.268876 -0.900577 0.649228" quat="0.558529 0.444101 -0.0201009 -0.700296" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0704002 0.0276183 0.001" pos="-0.182591 -0.39153 0.775138" quat="0.474463 -0.278368 -0.00785025 0.835066" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0759701 0.0288614 0.001" pos="-0.245745 -0.635373 0.816936" quat="0.485366 0.383488 -0.27843 0.734734" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.101488 0.0313058 0.001" pos="0.159163 -0.814116 0.898732" quat="0.803676 -0.240528 0.0317315 -0.543364" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.105069 0.0337813 0.001" pos="0.223098 -0.698361 0.910139" quat="0.902699 -0.378343 -0.202177 -0.0334101" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.054232 0.0195996 0.001" pos="0.0746463 -0.262269 0.751233" quat="0.279378 0.408213 -0.034961 0.868383" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0758334 0.0263294 0.001" pos="0.216189 -0.891985 0.696942" quat="0.433151 -0.181081 0.48753 -0.736142" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.114832 0.05 0.001" pos="0.12792 -0.781548 0.93456" quat="0.61151 -0.265745 0.0782321 -0.741158" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0585462 0.0248114 0.001" pos="0.210251 -0.633981 0.909771" quat="0.936058 -0.292676 -0.14286 0.133147" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0450871 0.0196312 0.001" pos="-0.15926 -0.413663 0.813777" quat="0.66747 -0.0592502 0.151006 0.726753" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0696105 0.0257643 0.001" pos="-0.122583 -0.322989 0.644518" quat="0.252373 -0.16431 0.275146 0.91302" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0471057 0.0192533 0.001" pos="-0.0318762 -0.438222 0.681315" quat="0.107658 -0.059563 0.264045 0.956631" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0435045 0.0168765 0.001" pos="0.144089 -0.713511 0.930824" quat="0.701864 -0.130279 -0.0799357 -0.695719" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.059854 0.025206 0.001" pos="-0.0308986 -0.67277 0.903433" quat="0.780218 0.550136 0.0223783 0.296833" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0800386 0.0291652 0.001" pos="0.169733 -0.678811 0.950617" quat="0.433635 0.452443 -0.200715 0.752974" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0684445 0.0246696 0.001" pos="-0.0984145 -0.409152 0.843641" quat="0.748236 0.517708 0.163196 0.381429" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0950215 0.0377912 0.001" pos="-0.312166 -0.715691 0.675155" quat="0.117289 0.375057 -0.0957312 -0.914555" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0693069 0.0245982 0.001" pos="-0.222217 -0.482549 0.85273" quat="0.13605 -0.231813 0.0959341 -0.95841" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0913205 0.0291771 0.001" pos="-0.116597 -0.803889 0.710496" quat="0.879043 0.100071 0.134318 -0.44635" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.100164 0.0324804 0.001" pos="0.00931354 -0.309241 0.747232" quat="0.784759 -0.361031 -0.337966 0.373616" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.112652 0.0416677 0.001" pos="-0.0955606 -0.464499 0.747345" quat="0.130114 -0.0444868 -0.307667 -0.941505" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0536202 0.0197041 0.001" pos="0.178132 -0.713735 0.92721" quat="0.8605 -0.13048 -0.0811077 -0.485733" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0727668 0.0236413 0.001" pos="-0.200026 -0.53875 0.843543" quat="0.301531 -0.281617 0.025323 -0.910566" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.117161 0.0489548 0.001" pos="-0.253669 -0.540359 0.870752" quat="0.257087 -0.196236 -0.0281391 -0.945836" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.102323 0.040159 0.001" pos="-0.21201 -0.853891 0.700823" quat="0.524409 0.34097 0.0938317 -0.774551" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0691527 0.0226099 0.001" pos="0.195307 -0.323489 0.713724" quat="0.919945 -0.376023 0.110935 0.00141222" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112589 0.0416361 0.001" pos="0.144546 -0.878114 0.821316" quat="0.790349 0.0906429 0.0952787 -0.598377" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0843671 0.0348041 0.001" pos="-0.0967859 -0.858935 0.766846" quat="0.56007 -0.30383 0.633986 -0.438259" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0650189 0.0210894 0.001" pos="-0.0938399 -0.42158 0.852433" quat="0.886884 0.289716 -0.0335046 0.358299" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0991763 0.0345061 0.001" pos="-0.217914 -0.55015 0.866134" quat="0.363169 -0.219752 -0.166653 -0.889968" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0859193 0.0352442 0.001" pos="-0.00352595 -0.670698 0.910444" quat="0.841789 0.481692 -0.0253509 0.242324" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0831861 0.0346147 0.001" pos="0.126066 -0.565256 0.876989" quat="0.614081 0.217517 0.104503 0.751445" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105107 0.0461818 0.001" pos="0.149325 -0.539572 0.941832" quat="0.724995 0.00563796 -0.125698 0.677164" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0860319 0.0320273 0.001" pos="0.116394 -0.232772 0.711933" quat="0.764423 0.0265861 0.0968296 0.636848" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0605307 0.0246817 0.001" pos="0.313535 -0.839315 0.70501" quat="0.898705 0.0301321 0.15122 -0.410553" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0426284 0.0184636 0.001" pos="-0.215296 -0.81929 0.750134" quat="0.448587 0.277846 0.137633 -0.838229" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0872994 0.0355542 0.001" pos="-0.0810502 -0.486253 0.897717" quat="0.878088 0.260507 -0.397175 0.0578761" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0722986 0.0237378 0.001" pos="-0.259782 -0.667055 0.840976" quat="0.26261 0.614575 -0.11603 0.734759" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0420084 0.0180878 0.001" pos="0.0517248 -0.763979 0.849329" quat="0.187019 0.0339629 0.0958926 -0.977075" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.10078 0.0302784 0.001" pos="-0.203616 -0.379701 0.754946" quat="0.385247 -0.321655 -0.131201 0.854932" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.124841 0.0441558 0.001" pos="0.0764204 -0.399454 0.776194" quat="0.961469 0.0955849 -0.252611 0.0512679" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.100547 0.0420103 0.001" pos="-0.0209999 -0.749021 0.920466" quat="0.849671 0.105527 -0.453658 0.24722" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.111458 0.0490809 0.001" pos="-0.192383 -0.878382 0.705105" quat="0.571783 0.401665 0.0372863 -0.71438" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0439668 0.0189083 0.001" pos="0.111385 -0.733519 0.913887" quat="0.512875 0.50901 -0.127606 0.6794" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.121219 0.0390357 0.001" pos="-0.190079 -0.840488 0.667858" quat="0.619431 0.276862 0.185326 -0.71085" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.103925 0.0422189 0.001" pos="-0.264191 -0.473799 0.825033" quat="0.018496 -0.077845 0.285352 -0.955077" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0541854 0.0164045 0.001" pos="-0.132891 -0.817686 0.79672" quat="0.949587 -0.0962282 -0.0666305 -0.290835" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.103575 0.0329942 0.001" pos="-0.103743 -0.372697 0.756311" quat="0.69096 0.416134 0.438076 0.396858" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100302 0.0359722 0.001" pos="-0.15345 -0.686656 0.836885" quat="0.753778 0.016781 -0.655857 0.0372776" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0651595 0.0213339 0.001" pos="0.158333 -0.276012 0.708538" quat="0.830269 -0.397885 -0.0215952 0.389711" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113251 0.0422826 0.001" pos="0.112834 -0.775776 0.957747" quat="0.616553 0.0402183 -0.292465 -0.729869" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0471888 0.017656 0.001" pos="0.0543503 -0.435578 0.783937" quat="0.900877 -0.252461 -0.338196 -0.101524" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.123162 0.05 0.001" pos="-0.0412784 -0.527607 0.785475" quat="0.647859 -0.330638 0.0120541 -0.686157" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0692235 0.0208436 0.001" pos="0.348237 -0.7797 0.711504" quat="0.994162 -0.0827217 0.0659029 0.0213279" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.097892 0.0366673 0.001" pos="0.153792 -0.622745 0.960047" quat="0.798812 -0.267715 -0.378825 0.38304" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0809845 0.0283848 0.001" pos="-0.155861 -0.823252 0.807122" quat="0.320713 0.00317778 -0.0570535 -0.945451" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0833534 0.0287208 0.001" pos="0.0558171 -0.681871 0.920337" quat="0.279045 0.430187 0.248073 0.821908" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0717755 0.0270594 0.001" pos="-0.122036 -0.421888 0.672247" quat="0.056421 -0.00819246 -0.0379326 -0.997653" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.12015 0.0390119 0.001" pos="0.00313074 -0.632364 0.943362" quat="0.300843 0.165334 0.158465 0.925768" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.110678 0.0392836 0.001" pos="-0.154967 -0.765041 0.910445" quat="0.0476684 0.437694 -0.0319704 0.89729" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0607519 0.0182869 0.001" pos="-0.00320016 -0.347372 0.735678" quat="0.881235 0.0950738 -0.117837 0.447773" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0706509 0.022785 0.001" pos="0.341327 -0.811234 0.69882" quat="0.954341 -0.199575 0.168207 -0.145288" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.129779 -0.331695 0.3" quat="0.962138 0 0 -0.272562" material="board"/>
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
    <body name="avocado" pos="-0.0197792 -0.371695 0.58713" quat="0.998776 -0.00771506 0.048849 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209742 0.0209742 0.0346609" pos="0 0 -0.000634924" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0204897 0.0204897 0.0344609" pos="0 0 0.000834969" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0332958 0.00112017 -0.000441927 0.0660921" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00112017 -0.000441927 0.0660921 0.00448068 -0.00176771 0.0988884" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00448068 -0.00176771 0.0988884 0.0100815 -0.00397734 0.131685" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0548198 -0.0035688 0.557064" xyaxes="-0.9955 -0.0947583 0 -0.00767902 0.0806733 0.996711" fovy="69.4"/>
  </worldbody>
</mujoco>
