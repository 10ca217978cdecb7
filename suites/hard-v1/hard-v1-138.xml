<mujoco model="hard-v1-138">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.327573" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.327573 0.0641689 -0.591959 0.505597" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0641689 -0.591959 0.505597 0.146248 -0.596157 0.633461" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.146248 -0.596157 0.633461 0.234038 -0.582517 0.691087" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.146248 -0.596157 0.633461 0.172857 -0.639253 0.739112" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.146248 -0.596157 0.633461 0.201726 -0.633002 0.70286" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0641689 -0.591959 0.505597 0.194952 -0.634484 0.568737" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.194952 -0.634484 0.568737 0.297698 -0.652425 0.572395" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.194952 -0.634484 0.568737 0.295097 -0.61038 0.614839" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.194952 -0.634484 0.568737 0.308881 -0.631123 0.598907" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.327573 0.122535 -0.530809 0.537453" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.122535 -0.530809 0.537453 0.146054 -0.511423 0.69737" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.146054 -0.511423 0.69737 0.12917 -0.490941 0.816054" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.146054 -0.511423 0.69737 0.153182 -0.523448 0.803519" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.122535 -0.530809 0.537453 0.282765 -0.55805 0.625397" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.282765 -0.55805 0.625397 0.393847 -0.532584 0.646134" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.282765 -0.55805 0.625397 0.346386 -0.596712 0.724317" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.282765 -0.55805 0.625397 0.33943 -0.571381 0.724501" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.327573 0.0185755 -0.468402 0.533975" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0185755 -0.468402 0.533975 -0.00284954 -0.464501 0.664134" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.00284954 -0.464501 0.664134 0.0088995 -0.49408 0.763011" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.00284954 -0.464501 0.664134 0.0244465 -0.47779 0.758079" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0185755 -0.468402 0.533975 0.0512066 -0.457658 0.662376" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0512066 -0.457658 0.662376 0.0538704 -0.468028 0.759939" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0512066 -0.457658 0.662376 0.0529979 -0.415997 0.737263" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0512066 -0.457658 0.662376 0.05042 -0.473719 0.762399" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0185755 -0.468402 0.533975 -0.000781179 -0.492089 0.680374" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.000781179 -0.492089 0.680374 -0.0421883 -0.520422 0.784692" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.000781179 -0.492089 0.680374 -0.0425554 -0.500013 0.761701" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.327573 -0.0539115 -0.498556 0.536967" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0539115 -0.498556 0.536967 -0.0502317 -0.417945 0.683791" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.0502317 -0.417945 0.683791 -0.0965225 -0.404383 0.80697" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0502317 -0.417945 0.683791 -0.0329698 -0.40229 0.806332" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0539115 -0.498556 0.536967 -0.0949392 -0.411293 0.653086" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.0949392 -0.411293 0.653086 -0.110595 -0.315953 0.705642" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.0949392 -0.411293 0.653086 -0.102259 -0.321838 0.720877" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.327573 -0.0474417 -0.563308 0.463759" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0474417 -0.563308 0.463759 -0.107139 -0.521464 0.540612" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.107139 -0.521464 0.540612 -0.12305 -0.477217 0.598291" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.107139 -0.521464 0.540612 -0.118606 -0.469599 0.596202" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0474417 -0.563308 0.463759 -0.0695988 -0.539631 0.563992" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0695988 -0.539631 0.563992 -0.0752303 -0.549089 0.62879" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0695988 -0.539631 0.563992 -0.0850164 -0.487367 0.625036" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0695988 -0.539631 0.563992 -0.0933958 -0.558542 0.636149" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0474417 -0.563308 0.463759 -0.0638431 -0.536319 0.580831" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0638431 -0.536319 0.580831 -0.0547537 -0.499505 0.664692" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0638431 -0.536319 0.580831 -0.0619971 -0.536724 0.656495" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.0984532 -0.368351 0.685629 -0.0368701 -0.345366 0.661949" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0539716 0.0177032 0.001" pos="0.0951834 -0.417208 0.781564" quat="0.805809 0.387512 0.0205663 0.447308" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0606461 0.0256404 0.001" pos="-0.112726 -0.418938 0.544034" quat="0.686827 -0.206365 0.122675 0.686027" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.090373 0.0286377 0.001" pos="-0.0294454 -0.354181 0.72715" quat="0.303355 -0.132607 -0.338054 0.880971" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.102148 0.0416639 0.001" pos="0.136566 -0.344342 0.708342" quat="0.859431 -0.346005 -0.0848863 0.366679" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0907417 0.0385367 0.001" pos="0.0313055 -0.492841 0.679952" quat="0.944395 0.222035 -0.0623469 0.234374" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0812567 0.0349678 0.001" pos="-0.032011 -0.28131 0.679303" quat="0.89316 -0.239872 0.040362 0.378283" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.115878 0.0377772 0.001" pos="-0.0998961 -0.447364 0.704896" quat="0.628755 0.28255 -0.0949687 0.718202" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120752 0.05 0.001" pos="0.181589 -0.474528 0.796603" quat="0.898897 -0.418431 -0.116349 -0.0579845" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0481563 0.0198408 0.001" pos="-0.00941407 -0.538227 0.674668" quat="0.919405 -0.171801 -0.189345 -0.298876" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0831311 0.0255918 0.001" pos="0.265348 -0.670747 0.72999" quat="0.92987 0.326505 -0.00944587 -0.169254" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0734635 0.0314394 0.001" pos="0.360558 -0.656966 0.531918" quat="0.88324 -0.109396 0.44237 -0.110582" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122481 0.0499352 0.001" pos="0.020435 -0.600173 0.831708" quat="0.850539 0.0753066 -0.334646 -0.398653" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0855126 0.0332054 0.001" pos="0.341105 -0.707265 0.555284" quat="0.843398 0.245907 0.0852342 -0.470047" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0733818 0.0233596 0.001" pos="0.279471 -0.724318 0.551104" quat="0.815331 -0.0999489 0.201021 -0.5337" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0435777 0.015 0.001" pos="0.0458756 -0.454212 0.781084" quat="0.633034 -0.196147 -0.393432 -0.637185" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0797497 0.0290788 0.001" pos="0.125686 -0.39646 0.822281" quat="0.675831 0.157686 0.117136 0.710399" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0493425 0.017757 0.001" pos="-0.144853 -0.378829 0.774955" quat="0.167436 -0.164441 -0.458281 0.857265" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0791714 0.0283925 0.001" pos="-0.132963 -0.502312 0.774615" quat="0.0957683 -0.000829441 0.317367 0.943454" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117788 0.05 0.001" pos="0.067375 -0.622224 0.817956" quat="0.00526227 0.320612 0.184753 0.929003" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0842362 0.0280553 0.001" pos="0.297588 -0.518513 0.632579" quat="0.735928 -0.193683 -0.312691 0.568438" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.05774 0.0204053 0.001" pos="0.302552 -0.567482 0.599266" quat="0.8447 0.0528625 -0.051197 0.530158" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114836 0.05 0.001" pos="0.148736 -0.630146 0.821356" quat="0.168074 0.517385 -0.239937 0.804049" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114411 0.0413903 0.001" pos="0.0160788 -0.438345 0.657995" quat="0.881601 0.164671 -0.0489268 0.439624" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0480606 0.0175208 0.001" pos="0.242122 -0.523664 0.712242" quat="0.751056 -0.00380277 -0.226476 0.620168" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0946388 0.038751 0.001" pos="0.0983069 -0.398992 0.776953" quat="0.882965 -0.239181 -0.193529 0.354558" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0714464 0.0298613 0.001" pos="-0.0412446 -0.335307 0.762065" quat="0.77779 0.240219 -0.0241779 0.580304" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0993036 0.0320238 0.001" pos="-0.172787 -0.544315 0.647206" quat="0.0592929 -0.276542 0.260692 -0.923065" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0544825 0.0185612 0.001" pos="0.421501 -0.490995 0.597829" quat="0.819101 -0.167557 0.33559 0.434026" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0775563 0.0272711 0.001" pos="-0.0482634 -0.590804 0.778759" quat="0.678286 0.0953539 -0.232904 -0.690356" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0865837 0.0367798 0.001" pos="-0.114731 -0.459737 0.638871" quat="0.421121 0.342758 0.242746 0.803896" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.086639 0.0306916 0.001" pos="-0.00891197 -0.30901 0.727562" quat="0.955466 0.191348 -0.0867466 0.207231" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.11609 0.05 0.001" pos="0.432773 -0.659371 0.697493" quat="0.829289 0.410249 -0.0610451 -0.374497" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0615414 0.0205645 0.001" pos="-0.106757 -0.422322 0.591048" quat="0.574366 -0.167578 0.157319 0.785667" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0842453 0.0338097 0.001" pos="-0.012805 -0.590593 0.760107" quat="0.652376 -0.377808 0.140621 -0.641788" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0935024 0.0336036 0.001" pos="-0.0713715 -0.565069 0.780037" quat="0.228614 -0.278982 0.56364 -0.743111" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.061548 0.0184875 0.001" pos="-0.042079 -0.422536 0.727445" quat="0.37383 0.296178 -0.0440336 0.877833" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.079762 0.0246206 0.001" pos="-0.136956 -0.641905 0.624618" quat="0.509579 -0.102404 0.281485 -0.806603" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0927386 0.0299959 0.001" pos="-0.0476759 -0.418116 0.804555" quat="0.384707 0.189648 -0.309352 0.848726" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0676179 0.0247042 0.001" pos="0.0330629 -0.42154 0.784187" quat="0.744063 0.327003 -0.0806757 0.577002" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.110015 0.0353238 0.001" pos="-0.227332 -0.305072 0.727203" quat="0.0766471 0.13465 0.182098 0.970997" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.120603 0.05 0.001" pos="0.190766 -0.742637 0.651552" quat="0.788993 -0.0424362 0.147927 -0.594816" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.095091 0.0366261 0.001" pos="-0.0106787 -0.342855 0.692965" quat="0.439792 0.142998 0.42001 0.78085" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0681877 0.0267607 0.001" pos="-0.0541729 -0.493322 0.659211" quat="0.728719 0.383233 -0.141951 0.549501" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0973194 0.0396752 0.001" pos="0.070809 -0.649754 0.772097" quat="0.142212 -0.220625 -0.223128 -0.938783" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0995508 0.0369213 0.001" pos="0.019294 -0.607164 0.657326" quat="0.950091 0.0995737 -0.157334 -0.250318" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0525518 0.0218625 0.001" pos="0.0238867 -0.532079 0.747156" quat="0.540723 -0.0999605 0.0722206 -0.832112" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0895271 0.0362537 0.001" pos="-0.045219 -0.487235 0.661481" quat="0.862361 -0.341158 -0.342078 -0.151416" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101151 0.0321623 0.001" pos="0.37276 -0.44052 0.601175" quat="0.801683 -0.103584 0.10982 0.578372" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0654515 0.0276892 0.001" pos="0.355504 -0.621686 0.534025" quat="0.831454 0.313758 0.447825 -0.0984518" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0774265 0.0237711 0.001" pos="-0.0332452 -0.604842 0.755438" quat="0.696686 0.00444947 -0.00520539 -0.717344" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0884252 0.0394787 0.001" pos="0.252678 -0.658709 0.67149" quat="0.976177 -0.0102383 0.0639902 -0.207072" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.114545 0.0381485 0.001" pos="0.270809 -0.574078 0.568322" quat="0.935197 0.0720157 0.343405 0.0479012" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.105614 0.0423648 0.001" pos="0.0473459 -0.597463 0.764886" quat="0.740389 0.475763 -0.391027 -0.269391" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.081989 0.0313527 0.001" pos="0.404635 -0.524807 0.753362" quat="0.877649 0.173252 -0.0839619 0.438937" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0897984 0.0382158 0.001" pos="0.273817 -0.571562 0.694019" quat="0.667112 0.31911 -0.415259 0.529802" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0784404 0.0345937 0.001" pos="0.419821 -0.539776 0.734151" quat="0.940553 -0.0911486 -0.086528 0.315538" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0819779 0.0277671 0.001" pos="0.125722 -0.40668 0.75332" quat="0.643047 -0.137834 -0.196341 0.727284" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0670568 0.0223308 0.001" pos="0.067279 -0.538857 0.762059" quat="0.143887 -0.202098 0.475733 -0.843878" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0847833 0.0323582 0.001" pos="0.201561 -0.439726 0.805091" quat="0.846546 -0.188861 -0.275687 0.414353" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.113928 0.0455138 0.001" pos="0.0505154 -0.588249 0.808543" quat="0.289662 -0.29415 0.356309 -0.838222" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.070735 0.0257032 0.001" pos="0.121937 -0.421648 0.779659" quat="0.943006 0.0918738 -0.122018 0.295653" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0454285 0.0199784 0.001" pos="0.232843 -0.646482 0.738097" quat="0.99337 -0.0977455 0.0142418 -0.0588118" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.05447 0.021115 0.001" pos="0.418361 -0.502213 0.70138" quat="0.83495 -0.00960426 -0.483891 0.261947" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113703 0.0428043 0.001" pos="0.245546 -0.631149 0.779979" quat="0.352777 -0.262632 -0.384013 -0.811854" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0500116 0.0157292 0.001" pos="0.329318 -0.662046 0.612708" quat="0.901582 -0.0882002 0.0301742 -0.422446" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0721359 0.0248346 0.001" pos="0.392968 -0.593069 0.684518" quat="0.851917 0.291611 -0.392162 -0.188174" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105253 0.0367967 0.001" pos="-0.00877293 -0.37276 0.794576" quat="0.614411 0.0990211 -0.271088 0.734306" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0967743 0.0402649 0.001" pos="-0.0402431 -0.419708 0.551872" quat="0.809382 -0.0501241 0.16077 0.56262" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0577322 0.0235625 0.001" pos="-0.0676752 -0.329488 0.749659" quat="0.87315 -0.000223378 -0.472164 0.121121" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.102741 0.0324432 0.001" pos="0.314811 -0.461085 0.73285" quat="0.713519 -0.00150081 -0.329586 0.618273" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0544641 0.0210652 0.001" pos="-0.0839194 -0.543314 0.72797" quat="0.267327 0.0805259 0.092725 -0.955748" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0518118 0.0197143 0.001" pos="0.182469 -0.587833 0.780674" quat="0.7471 0.117379 -0.327321 0.566502" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117518 0.0470355 0.001" pos="-0.179827 -0.512566 0.682146" quat="-0.0404749 0.203079 0.241264 0.94811" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.101628 0.0327498 0.001" pos="0.348453 -0.560506 0.566274" quat="0.87152 0.26685 0.143533 0.385542" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10069 0.037204 0.001" pos="0.321426 -0.732792 0.595392" quat="0.852681 -0.138238 0.0396241 -0.502251" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123324 0.0375206 0.001" pos="-0.217224 -0.439701 0.759598" quat="0.105668 0.0597429 -0.165837 -0.978654" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0900021 0.0277144 0.001" pos="-0.0259344 -0.445685 0.631946" quat="0.965142 -0.0582394 -0.216605 0.134877" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0539486 0.0235654 0.001" pos="0.192238 -0.567328 0.718689" quat="0.843592 0.171866 -0.203071 0.466451" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0902356 0.0302301 0.001" pos="-0.141765 -0.599709 0.683781" quat="0.306573 -0.164368 0.0780372 -0.934294" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100715 0.0415391 0.001" pos="0.0378759 -0.484404 0.678821" quat="0.964117 0.0488687 -0.103266 0.239639" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0495012 0.0188587 0.001" pos="0.155599 -0.699528 0.730436" quat="0.559581 0.251546 -0.283422 -0.737066" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0904565 0.0296583 0.001" pos="0.33111 -0.702189 0.488003" quat="0.759553 0.323474 0.3311 -0.456964" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0811735 0.0359975 0.001" pos="0.335925 -0.661772 0.641436" quat="0.712328 0.379775 -0.149242 -0.57104" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0499705 0.01979 0.001" pos="-0.0273954 -0.589701 0.668558" quat="0.845804 0.226647 -0.24405 -0.416755" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0489192 0.0160334 0.001" pos="0.107458 -0.492594 0.722271" quat="0.934167 0.265165 -0.151028 -0.184961" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.107996 0.0391128 0.001" pos="0.227204 -0.431341 0.826266" quat="0.846999 0.295249 -0.0196831 0.441626" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.117791 0.0380032 0.001" pos="0.326158 -0.593434 0.678683" quat="0.87181 -0.456588 0.0117089 0.177025" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.107817 0.0372574 0.001" pos="0.374784 -0.459575 0.711564" quat="0.812977 0.0770624 -0.339549 0.466729" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103067 0.0391402 0.001" pos="0.249708 -0.699206 0.623839" quat="0.889455 0.0057254 0.250062 -0.3825" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0627615 0.0233095 0.001" pos="0.420723 -0.579073 0.709833" quat="0.891416 0.4282 0.134547 0.0625994" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.120927 0.0387912 0.001" pos="0.467669 -0.559914 0.756947" quat="0.875323 -0.0732191 -0.452903 -0.152733" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.119428 0.05 0.001" pos="0.110337 -0.588751 0.777497" quat="0.842075 -0.0305605 -0.0581229 -0.535348" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.114707 0.0370893 0.001" pos="0.348549 -0.716903 0.656748" quat="0.864105 0.158979 -0.420927 -0.22554" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0801082 0.0317271 0.001" pos="-0.0718626 -0.476699 0.753295" quat="-0.107205 -0.258699 0.481465 -0.830526" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.122749 0.0459223 0.001" pos="-0.126492 -0.549467 0.740786" quat="0.559708 -0.190214 -0.550243 -0.589727" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.098106 0.039085 0.001" pos="-0.134766 -0.544499 0.730772" quat="0.301344 -0.235552 -0.281455 -0.880051" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110195 0.0365769 0.001" pos="-0.155382 -0.510691 0.810349" quat="0.479685 -0.0851478 -0.0261924 -0.872907" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0418523 0.0182694 0.001" pos="-0.0606641 -0.369177 0.832976" quat="0.832976 -0.344272 -0.374261 0.218075" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.105665 0.0371055 0.001" pos="-0.0674317 -0.4053 0.779168" quat="0.435712 0.343502 0.185615 0.810992" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0573237 0.0211489 0.001" pos="0.287958 -0.619914 0.660676" quat="0.930222 -0.0863549 0.249663 -0.254753" material="leaf"/>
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
    <body name="avocado" pos="-0.0242119 -0.348773 0.566461" quat="0.993858 0.0215127 -0.108555 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193445 0.0193445 0.0255064" pos="0 0 -0.00121045" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0182189 0.0182189 0.025125" pos="0 0 0.00159182" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0247168 0.000914256 0.000838395 0.0483895" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000914256 0.000838395 0.0483895 0.00365703 0.00335358 0.0720621" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00365703 0.00335358 0.0720621 0.00822831 0.00754555 0.0957348" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0508272 -0.0850992 0.558124" xyaxes="-0.994944 -0.10043 0 -0.00315789 0.0312847 0.999506" fovy="69.4"/>
  </worldbody>
</mujoco>
