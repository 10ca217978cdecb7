<mujoco model="hard-v2-160">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.317721" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.317721 -0.00904708 -0.60126 0.45299" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00904708 -0.60126 0.45299 -0.0833021 -0.602638 0.524711" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0833021 -0.602638 0.524711 -0.115821 -0.613919 0.597615" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0833021 -0.602638 0.524711 -0.147541 -0.598703 0.546233" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0833021 -0.602638 0.524711 -0.12102 -0.603715 0.58631" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.00904708 -0.60126 0.45299 -0.0654711 -0.717499 0.46192" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0654711 -0.717499 0.46192 -0.138706 -0.778903 0.429384" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0654711 -0.717499 0.46192 -0.0991366 -0.792229 0.510648" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.00904708 -0.60126 0.45299 0.047047 -0.650599 0.532019" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.047047 -0.650599 0.532019 0.100895 -0.688335 0.561197" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.047047 -0.650599 0.532019 0.0718351 -0.669223 0.608325" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.047047 -0.650599 0.532019 0.10974 -0.693163 0.551184" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.317721 0.114002 -0.539727 0.487543" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.114002 -0.539727 0.487543 0.252209 -0.507371 0.543669" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.252209 -0.507371 0.543669 0.364027 -0.515015 0.588017" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.252209 -0.507371 0.543669 0.335867 -0.464469 0.540029" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.114002 -0.539727 0.487543 0.139616 -0.523605 0.626692" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.139616 -0.523605 0.626692 0.17582 -0.449844 0.701704" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.139616 -0.523605 0.626692 0.19152 -0.473956 0.703151" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.317721 0.0908759 -0.463772 0.513984" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0908759 -0.463772 0.513984 0.179404 -0.386855 0.573562" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.179404 -0.386855 0.573562 0.235938 -0.35675 0.643092" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.179404 -0.386855 0.573562 0.246323 -0.339895 0.569636" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.179404 -0.386855 0.573562 0.215686 -0.335359 0.653287" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0908759 -0.463772 0.513984 0.0956473 -0.389564 0.644474" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0956473 -0.389564 0.644474 0.0689974 -0.343737 0.727874" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0956473 -0.389564 0.644474 0.101471 -0.291114 0.70327" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0956473 -0.389564 0.644474 0.12389 -0.366855 0.743254" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0908759 -0.463772 0.513984 0.124786 -0.336242 0.62221" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.124786 -0.336242 0.62221 0.11417 -0.273795 0.64148" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.124786 -0.336242 0.62221 0.179039 -0.284938 0.663811" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.124786 -0.336242 0.62221 0.124385 -0.274334 0.637127" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.317721 -0.0772625 -0.452769 0.612957" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0772625 -0.452769 0.612957 -0.132014 -0.479246 0.799419" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.132014 -0.479246 0.799419 -0.157401 -0.519016 0.917376" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.132014 -0.479246 0.799419 -0.101271 -0.482011 0.938852" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.132014 -0.479246 0.799419 -0.128793 -0.488565 0.934031" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0772625 -0.452769 0.612957 -0.0841508 -0.4223 0.859132" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0841508 -0.4223 0.859132 -0.107053 -0.390797 0.917771" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0841508 -0.4223 0.859132 -0.0514879 -0.43779 0.970349" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0841508 -0.4223 0.859132 -0.111184 -0.396929 0.923935" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0772625 -0.452769 0.612957 -0.239032 -0.392129 0.755242" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.239032 -0.392129 0.755242 -0.258318 -0.364815 0.830182" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.239032 -0.392129 0.755242 -0.307294 -0.403505 0.860283" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.239032 -0.392129 0.755242 -0.319759 -0.368505 0.796154" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.012" fromto="0.01 -0.5 0.317721 -0.13983 -0.627982 0.564656" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="-0.13983 -0.627982 0.564656 -0.316511 -0.735677 0.650801" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="-0.316511 -0.735677 0.650801 -0.470215 -0.759602 0.656633" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.006" fromto="-0.316511 -0.735677 0.650801 -0.441325 -0.739838 0.756654" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00848528" fromto="-0.13983 -0.627982 0.564656 -0.289216 -0.594242 0.763748" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="-0.289216 -0.594242 0.763748 -0.370062 -0.625038 0.92401" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="-0.289216 -0.594242 0.763748 -0.341373 -0.531141 0.921215" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="0.0798869 -0.362463 0.693795 0.0461172 -0.337809 0.669457" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.04533 0.0150864 0.001" pos="-0.151585 -0.778589 0.370688" quat="0.198795 -0.592209 0.248395 0.740317" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0732124 0.0232923 0.001" pos="-0.0471723 -0.852292 0.483789" quat="0.869145 -0.0811944 0.163906 -0.459489" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0706361 0.0295044 0.001" pos="-0.0899961 -0.845579 0.449539" quat="0.661522 0.274727 0.170181 -0.676721" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108997 0.045672 0.001" pos="0.121732 -0.469689 0.804957" quat="0.199436 -0.51172 -0.234763 -0.802031" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.118341 0.0407263 0.001" pos="-0.237616 -0.619497 0.531113" quat="0.111699 0.115197 0.36596 -0.916693" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.118993 0.0414732 0.001" pos="-0.223262 -0.443632 0.958106" quat="0.201026 0.199719 -0.234824 0.929817" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.110171 0.0492508 0.001" pos="-0.38791 -0.369952 0.698043" quat="-0.159354 -0.341277 -0.437899 0.816322" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104623 0.0314789 0.001" pos="0.254337 -0.356659 0.698314" quat="0.944244 0.0748895 -0.236846 -0.216099" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.115985 0.0480838 0.001" pos="0.150853 -0.57117 0.640304" quat="0.888512 -0.130155 -0.21049 0.386393" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.113284 0.0462112 0.001" pos="-0.229086 -0.444683 0.92935" quat="0.182974 -0.0415507 0.038616 -0.98148" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0973878 0.0342914 0.001" pos="0.180274 -0.340972 0.737592" quat="0.320171 0.400885 -0.411921 0.753062" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.106571 0.042617 0.001" pos="0.00505009 -0.262203 0.771437" quat="0.0831728 0.310677 0.131712 0.937664" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0427805 0.0170269 0.001" pos="-0.0130314 -0.480187 0.965804" quat="0.889336 -0.213934 0.121952 -0.38528" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.109917 0.0459916 0.001" pos="-0.481108 -0.624568 0.783755" quat="0.472877 0.342271 0.312893 0.749223" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116335 0.0495779 0.001" pos="-0.287267 -0.72797 0.862556" quat="0.791085 -0.0419331 -0.142974 -0.593283" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0929338 0.0314333 0.001" pos="0.230424 -0.290108 0.485264" quat="0.602391 -0.407679 0.218604 0.650488" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0725675 0.0236813 0.001" pos="-0.0298059 -0.832941 0.503517" quat="0.913568 -0.00394281 -0.0507244 -0.40349" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.109346 0.0413077 0.001" pos="0.0599531 -0.383054 0.97719" quat="0.973513 0.0195648 -0.0237037 0.226558" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0718129 0.0250967 0.001" pos="-0.361609 -0.55309 0.970813" quat="0.619835 0.399628 -0.0148757 0.67519" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0586357 0.0207648 0.001" pos="-0.164121 -0.782291 0.543821" quat="0.0769743 0.229819 -0.0311573 0.969684" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0704647 0.0241444 0.001" pos="0.306207 -0.393914 0.619944" quat="0.972835 -0.0771318 0.102331 -0.192797" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0570134 0.0174108 0.001" pos="0.20397 -0.3044 0.573783" quat="0.741914 0.203034 0.373516 0.518486" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0667464 0.0262257 0.001" pos="0.0295442 -0.444529 0.964779" quat="0.854892 -0.516337 0.0456929 -0.0216263" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0622905 0.0272474 0.001" pos="-0.166821 -0.454154 0.961947" quat="0.029609 0.304872 0.507613 0.805298" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.121168 0.048704 0.001" pos="-0.212851 -0.86646 0.487521" quat="0.334689 -0.295479 0.174669 -0.877591" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0730106 0.0256717 0.001" pos="-0.0793045 -0.554718 0.645619" quat="0.81315 -0.266986 -0.483607 0.183383" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121763 0.0378289 0.001" pos="-0.213961 -0.491779 0.917162" quat="0.943462 -0.0563242 -0.230188 0.231777" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123795 0.05 0.001" pos="-0.395108 -0.385156 0.841566" quat="0.0590424 -0.0602382 0.275201 -0.957679" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0522104 0.0160664 0.001" pos="0.152483 -0.389478 0.683578" quat="0.46716 -0.328862 -0.25948 0.778641" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0623561 0.0204133 0.001" pos="-0.479115 -0.758369 0.586015" quat="-0.240639 0.475033 -0.410327 -0.740316" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0763943 0.0240793 0.001" pos="-0.084937 -0.413009 0.960882" quat="0.761989 -0.399127 -0.37424 0.346431" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.10947 0.0345149 0.001" pos="-0.519732 -0.829118 0.719582" quat="0.405998 0.142137 0.0512518 -0.901297" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.111825 0.0366565 0.001" pos="0.277126 -0.392807 0.651024" quat="0.947968 0.0273961 0.217443 0.230923" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0716019 0.0282084 0.001" pos="0.234636 -0.257445 0.621494" quat="0.607735 -0.4928 -0.189145 0.593321" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0513782 0.0179617 0.001" pos="0.337847 -0.48845 0.515404" quat="0.76262 -0.498486 0.211862 0.353605" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0731836 0.0257386 0.001" pos="-0.32759 -0.283301 0.814419" quat="0.668981 -0.00610439 -0.167488 0.724137" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0455588 0.0166975 0.001" pos="-0.301983 -0.549114 0.963556" quat="0.795905 -0.437901 -0.258419 -0.328631" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.123694 0.0479752 0.001" pos="0.350522 -0.365794 0.664636" quat="0.986203 0.116178 -0.0538438 -0.104913" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.124712 0.046341 0.001" pos="-0.241652 -0.584857 0.526683" quat="0.089792 -0.13317 0.159128 0.974106" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.106969 0.0392374 0.001" pos="-0.331204 -0.619794 1.00436" quat="0.65197 -0.341497 -0.181144 -0.652305" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0762214 0.0310447 0.001" pos="0.316233 -0.362718 0.604149" quat="0.982228 0.0122595 0.185973 -0.0221778" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0902013 0.0318879 0.001" pos="0.199014 -0.308764 0.705244" quat="0.938921 0.10428 0.095394 0.313772" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0706285 0.0241093 0.001" pos="-0.0661572 -0.792859 0.581286" quat="0.807903 -0.0445665 -0.57068 -0.140114" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0569423 0.0240864 0.001" pos="0.161872 -0.549395 0.707256" quat="0.437251 -0.604134 -0.0290459 -0.665575" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0464037 0.0174695 0.001" pos="0.151858 -0.458268 0.744268" quat="0.137932 0.427951 0.0676155 0.890652" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0711272 0.0235774 0.001" pos="0.0736293 -0.755317 0.609907" quat="0.621895 0.351657 -0.355534 -0.602644" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0431483 0.015 0.001" pos="0.102045 -0.693131 0.502846" quat="0.767798 -0.416816 0.486114 -0.0210707" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0811676 0.0291362 0.001" pos="-0.363799 -0.536809 0.947905" quat="0.501067 0.470427 0.175651 0.704824" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.106425 0.0421463 0.001" pos="0.285492 -0.253077 0.603844" quat="0.831194 -0.114751 0.121219 0.530335" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0682421 0.0303694 0.001" pos="-0.358502 -0.467606 0.84621" quat="0.43102 0.081459 0.0263503 -0.898271" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.107859 0.0408676 0.001" pos="0.0849868 -0.23378 0.536512" quat="0.144721 -0.563891 -0.302367 0.754756" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0484083 0.0217643 0.001" pos="-0.354685 -0.415722 0.820058" quat="0.367423 -0.299322 0.187854 -0.860301" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0533526 0.0217919 0.001" pos="-0.15367 -0.428758 0.955857" quat="0.537522 0.170582 -0.0351916 0.825066" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.116538 0.0468831 0.001" pos="0.380475 -0.414095 0.646354" quat="0.824757 0.0911174 -0.275859 0.485156" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0769195 0.0316441 0.001" pos="-0.192584 -0.473073 0.933986" quat="0.0182371 0.246413 0.104938 0.963294" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.101342 0.0347041 0.001" pos="0.102923 -0.781125 0.601471" quat="0.754259 -0.25436 0.228133 -0.560668" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0957141 0.0421316 0.001" pos="0.20085 -0.26733 0.745882" quat="0.968086 0.107792 -0.184145 0.131458" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0545267 0.0210168 0.001" pos="0.387846 -0.461065 0.621669" quat="0.744961 0.372946 -0.0618076 0.549658" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0726954 0.0263856 0.001" pos="0.17081 -0.652086 0.515427" quat="0.943984 -0.203026 0.141816 0.218091" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0734131 0.0235114 0.001" pos="0.309287 -0.388143 0.612462" quat="0.878423 0.436459 0.0359176 -0.191276" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122896 0.0494275 0.001" pos="-0.222465 -0.479531 0.945162" quat="0.842887 0.42687 -0.0799167 0.317705" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.123106 0.05 0.001" pos="0.235851 -0.228024 0.61006" quat="0.733845 -0.118709 -0.0338118 0.668009" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0751417 0.0278015 0.001" pos="-0.288396 -0.485743 0.881495" quat="0.660045 -0.360657 0.0875059 -0.653154" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0807668 0.0363031 0.001" pos="0.169461 -0.372357 0.697876" quat="0.173145 -0.508708 -0.25556 -0.803695" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0484064 0.0178954 0.001" pos="-0.361393 -0.35212 0.751226" quat="0.328009 -0.25318 0.486322 0.769286" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0918105 0.0388475 0.001" pos="0.0923071 -0.42683 0.77856" quat="0.711433 0.23073 -0.62492 -0.223836" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0595156 0.0198604 0.001" pos="-0.073675 -0.806888 0.579105" quat="0.814047 -0.0898806 -0.544439 -0.181203" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0967253 0.0423395 0.001" pos="0.208774 -0.36977 0.66668" quat="0.735391 0.190842 0.362097 0.54006" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.123404 0.0384169 0.001" pos="0.136494 -0.363439 0.721146" quat="0.108518 0.509143 -0.0921432 0.848827" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0705673 0.02585 0.001" pos="-0.1816 -0.672653 0.557042" quat="0.49162 -0.119671 0.0504874 -0.861069" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0608906 0.0259711 0.001" pos="-0.340925 -0.431747 0.7743" quat="0.34037 -0.184495 0.521518 -0.760348" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0989783 0.0407382 0.001" pos="0.0686128 -0.213602 0.556611" quat="0.403457 -0.369571 0.168116 0.819986" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0796787 0.0250792 0.001" pos="0.0505478 -0.225221 0.658226" quat="0.460568 -0.13767 0.266814 0.835305" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114019 0.0425635 0.001" pos="-0.15342 -0.485751 0.566321" quat="0.505071 0.253083 0.147788 0.811795" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.108637 0.0400415 0.001" pos="-0.0877948 -0.603002 0.949652" quat="0.816222 0.0077133 -0.107105 -0.567671" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0955893 0.0356822 0.001" pos="0.16796 -0.637331 0.50201" quat="0.951573 -0.190216 0.167616 0.173875" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.066131 0.0221073 0.001" pos="-0.205229 -0.453641 0.896689" quat="0.238001 0.289787 0.329261 0.866583" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.108278 0.0445441 0.001" pos="0.090038 -0.265652 0.58232" quat="0.618819 -0.294755 0.194382 0.70171" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0462101 0.019146 0.001" pos="-0.311589 -0.632408 0.934666" quat="0.725314 0.569132 -0.363075 0.134853" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121899 0.05 0.001" pos="-0.000356743 -0.256628 0.655856" quat="0.366069 -0.278378 -0.233791 0.856645" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.123733 0.0435555 0.001" pos="0.4498 -0.528943 0.48195" quat="0.888468 -0.191578 0.415821 0.0318574" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0990938 0.03583 0.001" pos="-0.0895023 -0.59249 0.951005" quat="0.73844 -0.13171 -0.0222107 -0.660958" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.103096 0.0342386 0.001" pos="-0.030813 -0.629316 0.635858" quat="0.296089 0.203588 -0.526153 0.770744" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0664784 0.0275531 0.001" pos="-0.160648 -0.561173 0.935182" quat="0.528088 -0.16645 0.0844492 -0.828424" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0647325 0.0220627 0.001" pos="-0.177109 -0.646119 0.554492" quat="0.289075 0.0873891 0.0806641 -0.949891" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.10887 0.0370789 0.001" pos="-0.0031998 -0.234361 0.63787" quat="0.153624 -0.0513451 -0.226185 0.960523" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.108345 0.0401635 0.001" pos="0.209504 -0.629718 0.550572" quat="0.9705 0.0408185 0.000225617 0.237621" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0907431 0.0406019 0.001" pos="-0.106995 -0.788087 0.615234" quat="0.221653 0.641215 -0.22054 0.700767" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0887161 0.0281435 0.001" pos="-0.189029 -0.669868 0.609251" quat="0.398399 -0.375859 0.02638 -0.836249" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0909522 0.0279133 0.001" pos="0.271925 -0.434067 0.668803" quat="0.866136 -0.472072 0.0468138 0.15737" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0902623 0.0405542 0.001" pos="0.168864 -0.187827 0.626962" quat="0.67565 -0.0566725 0.190371 0.70996" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0529541 0.0195839 0.001" pos="0.286808 -0.387978 0.617276" quat="0.912823 -0.348507 0.155313 -0.145514" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0846455 0.0281641 0.001" pos="-0.511744 -0.795082 0.72757" quat="0.326876 -0.319753 -0.269451 -0.84753" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.113378 0.0449532 0.001" pos="0.0703068 -0.409773 0.956206" quat="0.993661 -0.0460548 -0.00114373 0.102545" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0521235 0.0210898 0.001" pos="0.343094 -0.42613 0.486914" quat="0.755413 0.05258 0.549463 0.353096" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0460569 0.0184929 0.001" pos="-0.184444 -0.55636 0.872877" quat="0.463308 -0.024832 0.198295 -0.86337" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.102242 0.0375974 0.001" pos="-0.258321 -0.339521 0.943893" quat="0.440806 0.711879 0.0440502 0.544956" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.104531 0.0430546 0.001" pos="0.1787 -0.284798 0.780077" quat="0.403022 0.594366 -0.371007 0.588775" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.118596 0.039011 0.001" pos="-0.0442041 -0.676162 0.664074" quat="0.166301 -0.248903 -0.401747 -0.865443" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0992937 0.03763 0.001" pos="0.0279768 -0.772218 0.624579" quat="0.530019 -0.183288 0.112446 -0.820269" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0544237 0.0166907 0.001" pos="-0.155926 -0.367422 0.877438" quat="0.280584 -0.10513 0.151008 0.942028" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.12048 0.0378374 0.001" pos="0.220791 -0.244153 0.678497" quat="0.963693 -0.12079 0.0346368 0.235599" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0605799 0.022927 0.001" pos="-0.301455 -0.650236 0.933911" quat="0.908345 -0.0826777 -0.314271 -0.263264" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113418 0.0436974 0.001" pos="-0.132213 -0.873023 0.420428" quat="0.276964 0.529006 -0.258614 -0.759317" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0712512 0.0241532 0.001" pos="-0.0681277 -0.571273 0.655459" quat="0.881175 -0.00292464 -0.38147 0.279289" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.053752 0.0197895 0.001" pos="-0.336701 -0.676883 0.954439" quat="0.837359 -0.203581 -0.146165 -0.485819" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0575093 0.0207645 0.001" pos="0.0636256 -0.240331 0.667965" quat="0.423927 -0.243555 0.0749608 0.869107" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0947612 0.0413659 0.001" pos="-0.330148 -0.51915 0.913213" quat="0.651822 0.311086 -0.0840237 0.686508" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.043753 0.0153894 0.001" pos="0.0703526 -0.274172 0.669228" quat="0.151202 0.285766 -0.0465242 0.945152" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0948892 0.0400514 0.001" pos="0.268471 -0.488101 0.670699" quat="0.885466 0.464006 -0.0250421 -0.00449027" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0690923 0.0216733 0.001" pos="-0.025348 -0.510158 0.940938" quat="0.722607 0.43041 -0.278996 -0.463409" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0784829 0.0304521 0.001" pos="0.137044 -0.409328 0.621422" quat="0.561462 -0.306777 -0.08348 0.763989" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.119892 0.0432708 0.001" pos="0.0159791 -0.548439 0.94401" quat="0.753432 0.605855 -0.175434 -0.18575" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0679854 0.0272718 0.001" pos="0.188193 -0.405508 0.701433" quat="0.937247 -0.30264 0.0163075 -0.172368" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0724431 0.0314415 0.001" pos="0.0534743 -0.41654 0.762868" quat="0.548751 -0.253554 -0.281651 -0.745154" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.111772 0.0491393 0.001" pos="-0.101548 -0.766772 0.62298" quat="0.296717 0.604017 -0.303383 0.674597" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0575487 0.0244394 0.001" pos="-0.413814 -0.534835 0.919853" quat="0.0235487 -0.0135108 0.766821 -0.641287" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.071071 0.022728 0.001" pos="-0.444826 -0.693599 0.687151" quat="0.382263 0.106765 -0.267151 0.878127" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0581552 0.0243645 0.001" pos="0.374818 -0.479864 0.644647" quat="0.771024 0.228847 -0.412684 0.427601" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0569959 0.0248362 0.001" pos="-0.193327 -0.341792 0.835141" quat="0.950982 0.0934392 -0.168784 0.241692" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.123676 0.0455786 0.001" pos="0.292017 -0.496609 0.75194" quat="0.965278 0.011273 -0.217101 -0.144837" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.104243 0.0398519 0.001" pos="0.391081 -0.510746 0.454887" quat="0.756435 -0.488356 0.42877 0.0739602" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0437749 0.016227 0.001" pos="0.39128 -0.477167 0.557216" quat="0.662132 -0.610153 -0.0498067 0.432219" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0413647 0.015 0.001" pos="0.27465 -0.331613 0.613056" quat="0.874378 0.332608 0.318349 0.15326" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.090912 0.0399413 0.001" pos="-0.336868 -0.720948 0.916602" quat="0.626655 -0.437073 0.242081 -0.598053" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0667426 0.0245901 0.001" pos="0.141476 -0.262779 0.705716" quat="0.802635 0.0026241 -0.540257 0.252769" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0629994 0.020861 0.001" pos="-0.122004 -0.322212 0.888067" quat="0.604133 -0.143161 0.050608 0.782283" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.118114 0.0386314 0.001" pos="-0.530205 -0.648309 0.718678" quat="0.406341 0.0322077 0.415493 0.813151" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0610568 0.0273694 0.001" pos="0.245366 -0.302815 0.507208" quat="0.733951 0.0635194 0.591461 0.327805" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0557487 0.0185582 0.001" pos="0.341548 -0.477465 0.628778" quat="0.764924 0.252302 -0.388477 0.447573" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0736982 0.0319839 0.001" pos="-0.166554 -0.76906 0.555156" quat="0.121164 0.286205 -0.123855 0.942373" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0487883 0.0188684 0.001" pos="0.0685271 -0.249315 0.645046" quat="0.248508 0.0135221 -0.232004 0.940338" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.104121 0.0350402 0.001" pos="-0.15809 -0.467583 0.999051" quat="0.0931298 -0.285187 0.195912 -0.933603" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0600789 0.0208279 0.001" pos="0.380034 -0.453968 0.615681" quat="0.800259 -0.247613 -0.39429 0.3779" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0641807 0.0222902 0.001" pos="0.309726 -0.361438 0.614756" quat="0.982826 0.000801894 0.182033 -0.0302706" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0979438 0.0371241 0.001" pos="0.169819 -0.277294 0.698338" quat="0.744013 -0.440585 -0.211117 0.455806" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0798353 0.0318311 0.001" pos="-0.172325 -0.601114 0.877504" quat="0.309258 0.541372 -0.627152 -0.466858" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.110098 0.034831 0.001" pos="-0.350936 -0.422365 0.900833" quat="0.263825 -0.532106 -0.00677144 -0.804496" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0768428 0.0274618 0.001" pos="0.0039217 -0.397415 0.75513" quat="0.126005 -0.332809 0.47467 -0.805015" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.110324 0.0364493 0.001" pos="0.10255 -0.47428 0.786166" quat="0.00442011 0.505508 -0.00743309 0.862778" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.076838 -0.299347 0.3" quat="0.939982 0 0 -0.341224" material="board"/>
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
    <body name="avocado" pos="0.033162 -0.339347 0.576259" quat="0.998035 -0.0155829 0.060694 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224963 0.0224963 0.0226243" pos="0 0 -0.00783191" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150669 0.0150669 0.0201567" pos="0 0 0.0102995" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0284562 0.000173993 -0.000153996 0.0503321" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000173993 -0.000153996 0.0503321 0.00069597 -0.000615984 0.0722079" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00069597 -0.000615984 0.0722079 0.00156593 -0.00138597 0.0940838" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.04732 0.0116222 0.611281" xyaxes="-0.999111 -0.0421556 0 0.00464327 -0.110048 0.993915" fovy="69.4"/>
  </worldbody>
</mujoco>
