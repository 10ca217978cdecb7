<mujoco model="hard-v1-206">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.276229" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.276229 0.0602072 -0.577773 0.528404" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0602072 -0.577773 0.528404 0.0734817 -0.682182 0.655393" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0734817 -0.682182 0.655393 0.0808367 -0.773562 0.69722" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0734817 -0.682182 0.655393 0.111823 -0.697665 0.764132" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0602072 -0.577773 0.528404 0.0306216 -0.6095 0.698299" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0306216 -0.6095 0.698299 0.0318435 -0.597621 0.810707" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0306216 -0.6095 0.698299 0.0395796 -0.66246 0.793037" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0306216 -0.6095 0.698299 0.0724616 -0.605 0.822945" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.276229 0.0827648 -0.361124 0.510405" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0827648 -0.361124 0.510405 0.184256 -0.230106 0.603784" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0827648 -0.361124 0.510405 0.0853974 -0.220127 0.606641" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0827648 -0.361124 0.510405 0.249491 -0.252821 0.616328" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.249491 -0.252821 0.616328 0.25835 -0.246599 0.617968" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.249491 -0.252821 0.616328 0.256236 -0.248864 0.630753" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.249491 -0.252821 0.616328 0.262707 -0.248521 0.622411" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.276229 -0.0460164 -0.513668 0.457013" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0460164 -0.513668 0.457013 -0.163933 -0.527229 0.525139" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.163933 -0.527229 0.525139 -0.235272 -0.497657 0.569198" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.163933 -0.527229 0.525139 -0.236917 -0.564797 0.56781" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0460164 -0.513668 0.457013 -0.132672 -0.549913 0.52423" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.132672 -0.549913 0.52423 -0.168423 -0.612246 0.578782" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.132672 -0.549913 0.52423 -0.205162 -0.532499 0.578187" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.003" fromto="0.0306216 -0.6095 0.698299 0.0563172 -0.357919 0.653137" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0994896 0.0368774 0.001" pos="0.059263 -0.250844 0.612225" quat="0.348291 0.370133 0.00583097 0.861197" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122943 0.05 0.001" pos="-0.308957 -0.598281 0.618056" quat="0.371001 -0.257779 0.0912918 -0.887454" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0440078 0.01555 0.001" pos="-0.254116 -0.447247 0.544998" quat="0.576539 -0.089055 0.235606 0.777278" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0687633 0.0225072 0.001" pos="0.215277 -0.231493 0.527436" quat="0.893932 0.200309 0.379938 0.128099" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113778 0.05 0.001" pos="0.119573 -0.121818 0.629732" quat="0.49855 0.0174073 -0.172423 0.849362" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0819025 0.0343496 0.001" pos="0.0338315 -0.157263 0.557544" quat="0.47842 -0.0747555 0.363467 0.795875" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0528184 0.018556 0.001" pos="0.185964 -0.217671 0.53631" quat="0.823167 -0.106186 0.351398 0.433174" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102335 0.0308548 0.001" pos="-0.181611 -0.69419 0.501782" quat="0.60369 0.216977 0.195283 -0.741852" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.119015 0.043204 0.001" pos="0.17205 -0.51715 0.815464" quat="0.920265 0.173232 0.077463 0.342202" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.116158 0.0484457 0.001" pos="0.123924 -0.115915 0.600964" quat="0.525457 0.0696669 0.112701 0.84044" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.110684 0.0470783 0.001" pos="0.0140424 -0.679921 0.841076" quat="0.227631 0.243286 -0.473004 0.815637" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.112873 0.037177 0.001" pos="-0.318169 -0.476952 0.594113" quat="0.164313 0.33443 0.621704 0.688942" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0954757 0.0312745 0.001" pos="-0.096415 -0.692667 0.602281" quat="0.883691 -0.212114 -0.0203155 -0.416756" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0600501 0.02537 0.001" pos="0.135812 -0.172404 0.578122" quat="0.904757 0.131479 0.255673 0.314261" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.101676 0.0375814 0.001" pos="0.144508 -0.694335 0.822768" quat="0.839675 0.340746 -0.19535 -0.375069" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0693908 0.028607 0.001" pos="0.0440114 -0.70077 0.814268" quat="0.00364488 -0.31339 0.0476747 -0.94842" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0854965 0.0364563 0.001" pos="-0.186546 -0.420872 0.531826" quat="0.623 -0.271337 -0.275866 0.679813" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.056432 0.0220688 0.001" pos="-0.218404 -0.566792 0.556498" quat="0.0580067 0.0736197 0.206385 0.973972" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0893338 0.0367984 0.001" pos="0.212676 -0.312599 0.696858" quat="0.554808 -0.044427 -0.596126 -0.578661" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0442658 0.0171306 0.001" pos="-0.0249456 -0.606346 0.810711" quat="-0.00997683 -0.149223 0.456037 -0.877304" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.114813 0.05 0.001" pos="-0.0831741 -0.679276 0.759765" quat="0.171369 -0.138641 0.199569 -0.954769" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120028 0.0438349 0.001" pos="0.143813 -0.71981 0.738223" quat="0.945755 -0.0740727 0.0823097 -0.305428" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.106675 0.0454679 0.001" pos="-0.023809 -0.250432 0.612506" quat="0.123382 0.201615 0.0189831 0.971477" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0879307 0.0355821 0.001" pos="-0.320728 -0.534881 0.525536" quat="0.101968 0.272923 -0.326611 -0.899133" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.116756 0.0384279 0.001" pos="-0.239119 -0.41565 0.541168" quat="0.52396 -0.216327 -0.137961 0.812179" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0613514 0.0192751 0.001" pos="-0.146271 -0.655753 0.523504" quat="0.718635 0.192205 0.133923 -0.654741" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0638413 0.0247188 0.001" pos="0.145655 -0.162358 0.61545" quat="0.451673 0.226243 0.249955 0.826032" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0926109 0.0390829 0.001" pos="-0.182599 -0.441599 0.531114" quat="0.604429 0.0122103 0.0831074 0.792218" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0991198 0.0325286 0.001" pos="-0.264719 -0.439527 0.482817" quat="0.340887 -0.35752 -0.0310829 0.868913" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0728781 0.0257171 0.001" pos="0.133743 -0.178565 0.563174" quat="0.585421 0.0138615 0.208432 0.783356" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.122688 0.0462899 0.001" pos="-0.222751 -0.426862 0.503145" quat="0.528986 0.0241438 0.331672 0.780759" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.118221 0.0451186 0.001" pos="0.236235 -0.658644 0.749774" quat="0.950304 -0.275854 -0.0212549 0.142739" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.111296 0.0461895 0.001" pos="0.214488 -0.743803 0.714813" quat="0.960293 0.176444 0.0255255 -0.214602" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0943289 0.0319843 0.001" pos="-0.278546 -0.504698 0.506128" quat="-0.00319973 -0.351346 -0.39759 0.847625" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11048 0.0472566 0.001" pos="-0.0279077 -0.247903 0.611429" quat="0.0886094 0.212472 0.212774 0.949595" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.098752 0.0366405 0.001" pos="0.0741197 -0.609486 0.825307" quat="0.515127 0.262521 -0.109983 0.808474" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.101357 0.0412325 0.001" pos="0.251066 -0.262966 0.693202" quat="0.872468 -0.160901 -0.397056 -0.235069" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0631738 0.0249075 0.001" pos="-0.218818 -0.464285 0.552398" quat="0.527727 -0.21422 -0.140672 0.80983" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0676041 0.0244226 0.001" pos="-0.108368 -0.644499 0.617078" quat="0.806137 -0.428054 -0.141665 -0.383203" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0988013 0.0344711 0.001" pos="-0.266895 -0.657547 0.511217" quat="0.451152 0.391358 -0.147722 -0.788339" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0514009 0.0207498 0.001" pos="-0.240784 -0.569958 0.633897" quat="0.514151 -0.454456 -0.505852 -0.522716" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0524344 0.0158966 0.001" pos="-0.126852 -0.605446 0.62172" quat="0.804277 -0.291186 -0.445363 -0.264578" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0677622 0.0248836 0.001" pos="0.256128 -0.245377 0.575842" quat="0.790599 0.598917 0.0818024 -0.0977684" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104217 0.0386272 0.001" pos="0.131258 -0.310036 0.666141" quat="0.450849 0.576427 -0.42247 0.534777" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0893746 0.0268644 0.001" pos="0.0505638 -0.696442 0.819831" quat="0.6301 -0.44054 0.156313 -0.620052" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0614147 0.0227904 0.001" pos="0.0477073 -0.534434 0.807783" quat="0.645893 -0.0651098 -0.301425 0.698374" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0916462 0.0381495 0.001" pos="0.0590883 -0.503619 0.851474" quat="0.615195 0.2483 0.0696366 0.745005" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0554195 0.0203047 0.001" pos="0.261915 -0.20125 0.671935" quat="0.683578 0.226666 -0.328045 0.611335" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0596429 0.0183295 0.001" pos="-0.280934 -0.497685 0.514184" quat="-0.0130053 -0.344253 -0.125455 0.930366" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0525884 0.0212534 0.001" pos="0.0923176 -0.559341 0.741757" quat="0.912701 0.120895 0.0540011 0.386582" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0817109 0.0344407 0.001" pos="0.235813 -0.258114 0.679198" quat="0.791456 -0.383113 -0.337846 -0.335682" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0785126 0.0284742 0.001" pos="0.0886821 -0.230539 0.698" quat="0.676433 0.245477 -0.670279 0.181398" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10041 0.0337161 0.001" pos="-0.0676417 -0.664929 0.825175" quat="0.0598347 -0.192309 -0.0914738 -0.975228" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0784802 0.0264361 0.001" pos="-0.242849 -0.629741 0.531501" quat="0.218331 0.144383 0.323529 -0.909293" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10363 0.0372381 0.001" pos="-0.272804 -0.635148 0.532604" quat="0.0966277 0.193944 -0.133769 -0.967034" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.1201 0.047562 0.001" pos="0.0961679 -0.86517 0.599341" quat="0.738746 0.105504 0.414962 -0.520509" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0519834 0.015823 0.001" pos="-0.271196 -0.519142 0.521587" quat="0.0857468 0.288028 -0.0699388 -0.951208" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0755325 0.0320402 0.001" pos="0.124251 -0.154237 0.558216" quat="0.84357 0.0545118 0.34348 0.409193" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0753141 0.0288881 0.001" pos="0.166594 -0.19049 0.598216" quat="0.974698 0.0216122 0.0159693 0.221903" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.10062 0.0372656 0.001" pos="0.101631 -0.173798 0.554928" quat="0.52135 -0.193514 -0.189101 0.809313" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107256 0.0384062 0.001" pos="-0.281443 -0.617023 0.54702" quat="0.342708 0.14753 -0.129568 -0.918694" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102305 0.0379024 0.001" pos="0.118903 -0.170376 0.670123" quat="0.251906 0.44139 0.207525 0.835854" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0600088 0.0229974 0.001" pos="0.132102 -0.787329 0.750217" quat="0.908383 0.128723 -0.395278 -0.0450132" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0771732 0.0320044 0.001" pos="0.202753 -0.277874 0.502377" quat="0.946529 -0.0385999 0.286562 0.143092" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104606 0.0462613 0.001" pos="0.115889 -0.146804 0.576851" quat="0.52319 0.154042 0.299298 0.78292" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.117195 0.0391636 0.001" pos="0.160966 -0.130069 0.546187" quat="0.870764 -0.166103 0.181369 0.425777" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0414695 0.0186045 0.001" pos="0.0353541 -0.648899 0.815238" quat="0.491889 -0.178957 -0.179254 -0.832999" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.117812 0.0408907 0.001" pos="0.00661371 -0.787786 0.763956" quat="0.612041 -0.0360473 0.223505 -0.757729" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0944193 0.0383557 0.001" pos="0.0047828 -0.204041 0.53881" quat="0.368676 0.00944575 0.426978 0.825638" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0538716 0.0184152 0.001" pos="-0.256047 -0.506523 0.541132" quat="0.295365 -0.0465731 -0.0324784 0.953696" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0412012 0.015 0.001" pos="-0.205959 -0.480086 0.571131" quat="0.625612 0.0769262 0.081529 0.77204" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0443589 0.015 0.001" pos="0.102409 -0.655697 0.830452" quat="0.866155 0.0451172 -0.0984163 -0.487907" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0684894 0.0253353 0.001" pos="0.103598 -0.557711 0.825841" quat="0.92144 -0.284024 -0.162842 0.209191" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0675221 0.0262178 0.001" pos="0.131928 -0.547795 0.821844" quat="0.884436 0.279432 0.119438 0.354156" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104901 0.0357918 0.001" pos="0.136805 -0.704631 0.744325" quat="0.911677 0.299493 -0.0470796 -0.277368" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0731077 0.0225094 0.001" pos="0.247376 -0.161793 0.636171" quat="0.668861 -0.0780618 -0.142611 0.725392" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.08905 0.0335693 0.001" pos="0.0116194 -0.533625 0.863714" quat="0.416974 0.211799 -0.10322 0.877849" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0483305 0.0169262 0.001" pos="0.13693 -0.769448 0.682254" quat="0.952541 0.231671 -0.0317125 -0.194904" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.115927 0.0458238 0.001" pos="0.12068 -0.169708 0.694033" quat="0.505008 0.158972 -0.511503 0.676801" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0785212 0.0316101 0.001" pos="0.259946 -0.184122 0.685364" quat="0.548083 0.466523 -0.052386 0.692255" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.095721 0.0326933 0.001" pos="0.214158 -0.150524 0.65935" quat="0.555024 -0.0439124 -0.294137 0.776855" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0709886 0.0312182 0.001" pos="-0.170328 -0.577459 0.648813" quat="0.110398 0.653738 0.0516435 0.746841" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0830535 0.0302471 0.001" pos="0.0147018 -0.502011 0.824103" quat="0.550759 -0.330537 -0.481765 0.596081" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0786584 0.0291939 0.001" pos="0.0067907 -0.558803 0.870955" quat="0.348328 0.1695 -0.320775 0.864315" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0847101 0.0380312 0.001" pos="0.126306 -0.79276 0.616335" quat="0.852725 0.133659 0.298435 -0.407347" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0452479 0.0170106 0.001" pos="-0.279008 -0.530573 0.549456" quat="0.278683 0.11722 0.0875338 -0.949175" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0783981 0.0236933 0.001" pos="-0.272082 -0.570852 0.530752" quat="0.293447 0.0904147 0.494433 -0.813173" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.113577 0.0443521 0.001" pos="-0.0625845 -0.513474 0.83383" quat="0.347263 0.110472 0.0370765 0.9305" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0501826 0.0154058 0.001" pos="0.118177 -0.24825 0.644523" quat="0.860509 0.12155 -0.491572 0.0557412" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.100035 0.0329418 0.001" pos="-0.0198106 -0.198431 0.627284" quat="0.144971 0.151186 0.10252 0.972428" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0416992 0.0179292 0.001" pos="0.203274 -0.19224 0.566111" quat="0.806706 -0.130124 0.336303 0.468181" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0692767 0.024569 0.001" pos="0.107675 -0.564541 0.826768" quat="0.960559 -0.164987 -0.130443 0.181909" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0771837 0.0296181 0.001" pos="-0.0328143 -0.711683 0.777382" quat="0.336702 -0.0549984 0.120088 -0.932301" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0668562 0.0293813 0.001" pos="0.160416 -0.240164 0.669849" quat="0.426193 0.520074 -0.390701 0.628678" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.111609 0.0451907 0.001" pos="0.186713 -0.65228 0.807499" quat="0.866995 -0.460536 0.109746 -0.155508" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0668571 0.028073 0.001" pos="0.0463617 -0.682289 0.80736" quat="0.217727 0.260635 -0.381397 0.859768" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0480309 0.017068 0.001" pos="0.0698407 -0.816836 0.653021" quat="0.497197 0.40735 0.076489 -0.762241" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0447395 0.015 0.001" pos="0.0844209 -0.179206 0.565549" quat="0.64241 -0.282958 0.178861 0.689386" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11133 0.0437697 0.001" pos="0.0464308 -0.718994 0.868128" quat="0.633003 -0.0320994 -0.26807 -0.725545" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0680043 0.0230114 0.001" pos="0.0464885 -0.159839 0.564915" quat="0.499913 -0.12533 0.301697 0.802096" material="leaf"/>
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
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_194" type="sphere" size="0.001" pos="244 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_195" type="sphere" size="0.001" pos="245 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_196" type="sphere" size="0.001" pos="246 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_197" type="sphere" size="0.001" pos="247 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0398459 -0.350497 0.540755" quat="0.995828 0.0100822 0.0906931 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192247 0.0192247 0.0249012" pos="0 0 -0.00626803" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142598 0.0142598 0.0229263" pos="0 0 0.00824289" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291692 -0.000456964 -0.00057036 0.0573242" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000456964 -0.00057036 0.0573242 -0.00182786 -0.00228144 0.0854791" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00182786 -0.00228144 0.0854791 -0.00411268 -0.00513324 0.113634" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0541258 -0.0639968 0.532412" xyaxes="-0.99876 0.0497808 0 0.00144728 0.029037 0.999577" fovy="69.4"/>
  </worldbody>
</mujoco>
