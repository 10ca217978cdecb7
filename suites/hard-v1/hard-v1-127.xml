<mujoco model="hard-v1-127">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.251102" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.251102 0.00934612 -0.660383 0.465339" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00934612 -0.660383 0.465339 0.0631714 -0.79568 0.534341" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0631714 -0.79568 0.534341 0.066083 -0.833762 0.537823" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0631714 -0.79568 0.534341 0.0991072 -0.827686 0.583244" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0631714 -0.79568 0.534341 0.061061 -0.831934 0.565358" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00934612 -0.660383 0.465339 0.00854949 -0.831254 0.539077" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="0.00934612 -0.660383 0.465339 -0.0106322 -0.834579 0.543538" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.251102 0.0974965 -0.512117 0.401898" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0974965 -0.512117 0.401898 0.189403 -0.554993 0.432106" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.189403 -0.554993 0.432106 0.229818 -0.606643 0.465868" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.189403 -0.554993 0.432106 0.230299 -0.590276 0.483271" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.189403 -0.554993 0.432106 0.267034 -0.541991 0.444995" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0974965 -0.512117 0.401898 0.193191 -0.495206 0.452396" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.193191 -0.495206 0.452396 0.251002 -0.506994 0.501278" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.193191 -0.495206 0.452396 0.272186 -0.467104 0.466671" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0974965 -0.512117 0.401898 0.210597 -0.51095 0.435083" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.210597 -0.51095 0.435083 0.283478 -0.529164 0.478706" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.210597 -0.51095 0.435083 0.295242 -0.48848 0.435156" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.251102 0.00426227 -0.429251 0.373873" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.00426227 -0.429251 0.373873 -0.0318878 -0.411061 0.449836" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0318878 -0.411061 0.449836 -0.0519163 -0.411296 0.506894" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.0318878 -0.411061 0.449836 -0.0805882 -0.377848 0.484696" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.00426227 -0.429251 0.373873 0.0312471 -0.363769 0.422288" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0312471 -0.363769 0.422288 0.0511097 -0.341334 0.467521" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0312471 -0.363769 0.422288 0.0411852 -0.32608 0.47746" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0312471 -0.363769 0.422288 0.0264183 -0.32205 0.474017" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.251102 -0.0823154 -0.54291 0.477252" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0823154 -0.54291 0.477252 -0.180646 -0.605527 0.572665" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.180646 -0.605527 0.572665 -0.243147 -0.689365 0.617632" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.180646 -0.605527 0.572665 -0.209461 -0.65923 0.64118" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.180646 -0.605527 0.572665 -0.211154 -0.659827 0.641006" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0823154 -0.54291 0.477252 -0.196624 -0.51341 0.595207" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.196624 -0.51341 0.595207 -0.297378 -0.466132 0.654198" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.196624 -0.51341 0.595207 -0.292822 -0.493347 0.638054" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.196624 -0.51341 0.595207 -0.253974 -0.460873 0.701215" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0823154 -0.54291 0.477252 -0.180802 -0.625167 0.576048" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.180802 -0.625167 0.576048 -0.217094 -0.70219 0.635511" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.180802 -0.625167 0.576048 -0.280807 -0.642234 0.630445" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.01 -0.5 0.251102 0.00769774 -0.348246 0.679102" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0979416 0.0425724 0.001" pos="-0.32219 -0.656677 0.64099" quat="0.00965149 0.00173267 0.0593141 0.998191" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119893 0.05 0.001" pos="0.309362 -0.418188 0.422918" quat="0.820544 -0.0355518 0.0716324 0.565962" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.116033 0.0481031 0.001" pos="-0.372015 -0.471889 0.55457" quat="-0.0426924 -0.344382 -0.179467 0.920527" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0773049 0.0309416 0.001" pos="-0.29676 -0.634537 0.65327" quat="0.0950832 0.116544 0.17261 0.973438" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0562405 0.0243862 0.001" pos="0.275844 -0.54133 0.481826" quat="0.791099 0.534243 0.0643882 0.290862" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.119879 0.0410722 0.001" pos="-0.308299 -0.611533 0.633935" quat="0.00782256 0.210437 0.37794 0.901563" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.10626 0.0339237 0.001" pos="-0.309886 -0.537195 0.653079" quat="0.515641 0.0112917 -0.283637 0.808416" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0882288 0.0364874 0.001" pos="-0.357129 -0.598897 0.576103" quat="0.290058 -0.214929 0.239639 0.901246" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0882862 0.0361158 0.001" pos="-0.249887 -0.679757 0.730849" quat="0.419947 0.406071 -0.438733 0.682835" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.108775 0.0409332 0.001" pos="0.00905874 -0.840998 0.654768" quat="0.60994 -0.360241 -0.529184 -0.46708" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0558024 0.0169361 0.001" pos="0.038771 -0.730568 0.546439" quat="0.832293 0.237203 -0.500564 -0.0214264" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0992357 0.0356856 0.001" pos="0.32621 -0.608548 0.379956" quat="0.775281 0.451053 0.107993 -0.428752" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.1194 0.0392308 0.001" pos="0.280194 -0.645679 0.432961" quat="0.796732 0.0975097 0.0230862 -0.595968" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.10584 0.0458335 0.001" pos="-0.0248499 -0.869056 0.436786" quat="0.599572 -0.038754 0.613259 -0.512762" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.101085 0.044186 0.001" pos="-0.279243 -0.599729 0.709673" quat="0.367873 0.240534 -0.285475 0.851655" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0476519 0.01522 0.001" pos="-0.248467 -0.428495 0.653109" quat="0.739876 0.0587826 -0.206229 0.63765" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0479313 0.017804 0.001" pos="-0.199045 -0.637744 0.698678" quat="0.74044 0.21899 -0.504623 0.386197" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0783218 0.02911 0.001" pos="-0.0727899 -0.322255 0.525467" quat="0.604764 0.149747 0.0290038 0.781662" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.122467 0.0387486 0.001" pos="-0.265211 -0.427619 0.733144" quat="0.552898 0.371049 -0.291052 0.68696" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.100363 0.0322011 0.001" pos="0.225599 -0.578303 0.54433" quat="0.627725 -0.286663 -0.391708 -0.608564" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.067457 0.0301752 0.001" pos="0.306068 -0.513095 0.417096" quat="0.741594 -0.548627 0.385489 -0.0210748" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0533766 0.0187332 0.001" pos="-0.0656728 -0.848005 0.581821" quat="-0.0679674 -0.304793 0.501962 -0.806545" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0765046 0.0331194 0.001" pos="-0.257249 -0.401581 0.604977" quat="0.637096 -0.177097 -0.0451648 0.748802" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0874991 0.0312078 0.001" pos="-0.0590493 -0.807352 0.610482" quat="0.478297 -0.105445 -0.804534 -0.335914" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0533085 0.0164395 0.001" pos="-0.0663113 -0.843453 0.577505" quat="0.192659 -0.22617 -0.318657 -0.900104" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.109816 0.0471138 0.001" pos="-0.090063 -0.82266 0.585577" quat="0.110141 -0.303275 0.156083 -0.933558" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0965671 0.0327685 0.001" pos="0.325556 -0.573142 0.512334" quat="0.961554 -0.0668823 -0.226336 0.140401" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0474229 0.0192711 0.001" pos="0.292766 -0.530926 0.391209" quat="0.821442 -0.269102 0.431743 0.257712" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.101194 0.0454422 0.001" pos="0.293632 -0.355011 0.444845" quat="0.73068 -0.241646 -0.0809311 0.633375" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0443861 0.0178837 0.001" pos="-0.229436 -0.48445 0.748023" quat="0.60334 -0.571085 -0.219298 -0.511616" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0524689 0.0201974 0.001" pos="-0.276877 -0.66062 0.638926" quat="0.00986513 0.016971 -0.0260265 -0.999469" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.124541 0.0442792 0.001" pos="-0.393678 -0.560947 0.661541" quat="0.344015 -0.0624017 0.037665 -0.936131" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0534735 0.0184037 0.001" pos="0.245903 -0.634722 0.437374" quat="0.817469 -0.173858 0.367387 -0.408099" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0958443 0.0374803 0.001" pos="-0.296534 -0.562402 0.679874" quat="0.307563 -0.258326 0.184756 -0.89696" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0993753 0.0408019 0.001" pos="-0.215917 -0.508341 0.798066" quat="0.734211 -0.356796 -0.355391 -0.455333" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0441412 0.0165668 0.001" pos="-0.241263 -0.737156 0.582845" quat="0.590989 0.408249 0.0171796 -0.695536" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.045324 0.0168532 0.001" pos="-0.330181 -0.540698 0.639122" quat="0.43624 -0.00588033 -0.00817311 -0.899774" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0748466 0.0248284 0.001" pos="0.0850288 -0.86262 0.518999" quat="0.95298 0.130708 0.0457068 -0.269548" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0420293 0.0167913 0.001" pos="0.055173 -0.861202 0.525598" quat="0.917828 -0.257604 0.193786 -0.231687" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0466357 0.0188747 0.001" pos="-0.300166 -0.497883 0.718407" quat="0.341963 -0.0913446 -0.161771 -0.921166" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.111207 0.034176 0.001" pos="-0.337888 -0.395722 0.56499" quat="0.476425 -0.193303 0.327875 0.79256" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0606578 0.0243785 0.001" pos="0.115405 -0.375066 0.46339" quat="0.88001 -0.433872 0.0276197 -0.191247" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0638161 0.0247234 0.001" pos="0.0631927 -0.255641 0.449784" quat="0.787275 0.140754 0.314443 0.511383" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0612148 0.0257024 0.001" pos="-0.327496 -0.582235 0.625062" quat="0.437466 -0.0482306 -0.0182542 0.897755" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0893552 0.0360451 0.001" pos="0.097663 -0.852695 0.573434" quat="0.956234 -0.110725 -0.180522 -0.201909" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.105913 0.0387209 0.001" pos="0.0870201 -0.405765 0.545666" quat="0.781219 -0.307232 -0.287363 -0.461224" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0442654 0.0190826 0.001" pos="0.27899 -0.580363 0.501908" quat="0.702538 -0.145804 -0.184103 -0.67178" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0834437 0.037232 0.001" pos="-0.198352 -0.776953 0.621224" quat="0.852657 -0.0221983 -0.00780951 -0.521941" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0916985 0.0373396 0.001" pos="-0.089435 -0.853652 0.612899" quat="0.155995 -0.326171 -0.164866 -0.917658" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0921222 0.0372755 0.001" pos="0.292761 -0.632449 0.496035" quat="0.733814 0.158359 -0.257978 -0.608183" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.116369 0.0465556 0.001" pos="0.286578 -0.482924 0.593497" quat="0.599619 0.452515 -0.367034 0.54861" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0597314 0.0246544 0.001" pos="-0.303887 -0.427232 0.671086" quat="0.629494 0.172337 -0.147638 0.743129" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0752608 0.0302266 0.001" pos="0.332462 -0.485472 0.352981" quat="0.836363 0.0817268 0.541048 -0.0329441" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0973561 0.0419601 0.001" pos="0.0148224 -0.90689 0.456405" quat="0.462316 0.56051 -0.0375004 -0.686066" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107332 0.0404202 0.001" pos="0.21021 -0.638665 0.582295" quat="0.447896 -0.468235 -0.361682 -0.670322" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0981224 0.0389889 0.001" pos="-0.335591 -0.441312 0.629798" quat="0.118087 -0.204189 -0.25651 0.937318" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0794174 0.0271055 0.001" pos="-0.013328 -0.330406 0.521232" quat="0.627957 0.514922 0.140024 0.566497" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.108236 0.048656 0.001" pos="-0.3432 -0.551681 0.590707" quat="0.352646 -0.206012 -0.188095 0.893208" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0898775 0.027853 0.001" pos="-0.100069 -0.784401 0.515809" quat="0.166905 -0.0125082 -0.205103 -0.964323" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.10358 0.0376382 0.001" pos="-0.313245 -0.54511 0.759971" quat="0.391704 -0.310887 0.0534993 -0.864324" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.101315 0.0426336 0.001" pos="-0.218553 -0.743076 0.566309" quat="0.635511 0.120121 0.189787 -0.7387" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.117048 0.0398565 0.001" pos="0.0673379 -0.836862 0.422324" quat="0.843557 0.0980456 0.321739 -0.418667" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0485636 0.015 0.001" pos="-0.0162193 -0.720411 0.430813" quat="0.378783 0.416401 -0.00590033 -0.826498" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0483613 0.0214414 0.001" pos="-0.288826 -0.693967 0.602836" quat="0.420819 0.339184 -0.302082 -0.785247" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0646693 0.0218613 0.001" pos="-0.207832 -0.408501 0.650712" quat="0.772156 -0.147546 -0.116287 0.607028" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0591849 0.0262501 0.001" pos="-0.00192632 -0.861116 0.476567" quat="0.525584 0.390546 0.138572 -0.74299" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.12089 0.05 0.001" pos="0.212688 -0.726149 0.403968" quat="0.505559 0.427408 -0.168961 -0.730195" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.048866 0.0192046 0.001" pos="0.274364 -0.576635 0.439384" quat="0.982363 0.153131 0.098766 0.0419542" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0681524 0.0220275 0.001" pos="-0.321286 -0.421877 0.671843" quat="0.21258 -0.223743 -0.156645 0.938196" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0729781 0.0256963 0.001" pos="0.0846221 -0.81355 0.549954" quat="0.928249 0.263438 -0.230997 -0.124881" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112772 0.0381665 0.001" pos="0.333281 -0.602942 0.359582" quat="0.84543 0.28813 0.263615 -0.36433" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117736 0.0456746 0.001" pos="0.163679 -0.626047 0.592363" quat="0.366393 -0.338831 -0.421232 -0.757306" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.087996 0.0296371 0.001" pos="-0.103436 -0.845139 0.566999" quat="0.0968117 -0.176523 0.207345 -0.957327" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0451382 0.015 0.001" pos="0.286273 -0.590383 0.478717" quat="0.978857 0.10588 -0.0931149 0.14818" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0759631 0.029774 0.001" pos="0.134537 -0.889087 0.530981" quat="0.855027 -0.0807227 0.306548 -0.410416" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0906892 0.0314531 0.001" pos="0.306393 -0.392914 0.425809" quat="0.769797 -0.22846 -0.116152 0.584574" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0945474 0.0373889 0.001" pos="0.345659 -0.505769 0.395205" quat="0.886246 0.223421 0.298862 -0.274467" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0461027 0.0159146 0.001" pos="-0.317583 -0.675242 0.594506" quat="0.321626 0.309234 0.0555572 -0.893221" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0610791 0.0248249 0.001" pos="-0.27745 -0.624612 0.580509" quat="0.0672119 -0.0517522 0.000798209 0.996395" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0816211 0.0277077 0.001" pos="0.272579 -0.486635 0.375911" quat="0.838319 0.0564322 0.414847 0.349197" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0572305 0.0215824 0.001" pos="0.0374588 -0.814963 0.578133" quat="0.893366 -0.039753 -0.405133 -0.19022" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0545135 0.0212851 0.001" pos="-0.35505 -0.501441 0.638094" quat="0.286627 0.0549314 0.226005 -0.929381" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0552772 0.0206065 0.001" pos="-0.311187 -0.59498 0.596009" quat="0.383481 -0.0614999 0.311094 0.867399" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0922725 0.0291183 0.001" pos="0.243367 -0.687612 0.443632" quat="0.722574 -0.227657 0.396496 -0.518507" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0787114 0.0256001 0.001" pos="0.291052 -0.381777 0.433633" quat="0.766779 -0.126466 0.127473 0.616285" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0804037 0.0257035 0.001" pos="-0.141099 -0.674564 0.705937" quat="0.92596 0.0295444 -0.368913 -0.0750195" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.079601 0.0340336 0.001" pos="-0.319782 -0.52685 0.722315" quat="0.427038 -0.418499 -0.324686 -0.732855" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0669148 0.0268585 0.001" pos="-0.0774017 -0.824039 0.569592" quat="-0.0505995 -0.264864 0.556765 -0.785684" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0822018 0.0307492 0.001" pos="0.0229159 -0.840167 0.444228" quat="0.737256 0.170285 0.366377 -0.541502" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0838441 0.0305843 0.001" pos="-0.292504 -0.648778 0.610023" quat="0.0256865 0.059395 0.0314866 0.997407" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0676464 0.02805 0.001" pos="-0.255959 -0.617168 0.694395" quat="0.283767 0.368857 -0.00168924 0.885109" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0596669 0.0209159 0.001" pos="-0.0762037 -0.866116 0.526777" quat="0.194169 0.15233 -0.170383 -0.953973" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0536538 0.0182653 0.001" pos="-0.0358167 -0.357978 0.519698" quat="0.772996 0.182842 -0.402916 0.454648" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0578962 0.0194805 0.001" pos="0.0236947 -0.859419 0.489653" quat="0.845567 0.0225868 0.333602 -0.416192" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.1147 0.05 0.001" pos="-0.336361 -0.599272 0.672986" quat="0.483283 -0.0789268 -0.226255 -0.842031" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0810042 0.0274474 0.001" pos="0.128547 -0.391885 0.493305" quat="0.873605 0.374323 -0.238971 -0.198974" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110455 0.0435947 0.001" pos="-0.310074 -0.753765 0.571474" quat="0.260006 0.235473 0.0979569 -0.931318" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103239 0.0359775 0.001" pos="-0.357315 -0.484092 0.561369" quat="-0.0874734 0.319772 -0.283181 -0.899946" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0499459 0.0154724 0.001" pos="0.273636 -0.574219 0.518715" quat="0.375435 -0.58668 0.171286 -0.69679" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0775362 0.030867 0.001" pos="0.331864 -0.564934 0.41289" quat="0.907795 -0.0171291 0.35446 -0.223547" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0431876 0.0151402 0.001" pos="0.298976 -0.454001 0.41707" quat="0.835776 0.196098 0.512566 0.0173312" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.114616 0.0419105 0.001" pos="0.0221389 -0.924992 0.456636" quat="0.713632 -0.342265 0.572464 -0.21417" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0795324 0.0303715 0.001" pos="-0.251029 -0.536882 0.746213" quat="0.591338 -0.313746 -0.240417 -0.70291" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0703532 0.0216589 0.001" pos="-0.205208 -0.428785 0.643353" quat="0.744202 -0.0510182 -0.3345 0.575909" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0980217 0.0338776 0.001" pos="-0.260961 -0.575578 0.699797" quat="0.338989 -0.441337 0.199408 -0.806564" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0949733 0.0388024 0.001" pos="0.36854 -0.474317 0.515907" quat="0.908785 0.0858152 -0.393791 0.108044" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.122225 0.0403809 0.001" pos="-0.198518 -0.507731 0.817609" quat="0.832441 -0.0944542 -0.480442 -0.259412" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0583009 0.0218625 0.001" pos="0.0896988 -0.871511 0.593495" quat="0.774818 -0.249772 -0.341139 -0.469995" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.077938 0.0348968 0.001" pos="0.0311837 -0.893283 0.473674" quat="0.66946 0.416646 0.155231 -0.595091" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.105591 0.0402236 0.001" pos="-0.299023 -0.387496 0.603489" quat="0.584192 0.001017 0.145302 0.798503" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.121171 0.037468 0.001" pos="-0.12973 -0.780507 0.584167" quat="0.842441 -0.222044 0.219387 -0.439158" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0739508 0.0237449 0.001" pos="-0.345888 -0.59955 0.587377" quat="0.331947 -0.154878 0.321963 0.87302" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.045406 0.0190796 0.001" pos="0.0181065 -0.857186 0.489067" quat="0.609004 0.455688 0.115283 -0.638883" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.110221 0.0477991 0.001" pos="-0.23528 -0.556501 0.765613" quat="0.704269 -0.0953461 -0.477776 -0.516377" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0942701 0.0302308 0.001" pos="0.0372955 -0.885615 0.446999" quat="0.496485 0.349989 0.324105 -0.725235" material="leaf"/>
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
    <body name="avocado" pos="0.0256636 -0.364067 0.568522" quat="0.998126 -0.0581876 -0.0189627 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219085 0.0219085 0.0234467" pos="0 0 -0.00899378" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141081 0.0141081 0.020613" pos="0 0 0.0118274" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0304405 -0.0015258 0.000314418 0.0577166" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0015258 0.000314418 0.0577166 -0.00610319 0.00125767 0.0849927" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00610319 0.00125767 0.0849927 -0.0137322 0.00282977 0.112269" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0338768 -0.0605675 0.545865" xyaxes="-0.999634 0.0270514 0 0.00201318 0.0743931 0.997227" fovy="69.4"/>
  </worldbody>
</mujoco>
