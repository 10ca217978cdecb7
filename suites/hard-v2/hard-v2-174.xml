<mujoco model="hard-v2-174">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.297356" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.297356 0.0876276 -0.487895 0.419842" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0876276 -0.487895 0.419842 0.165013 -0.45348 0.449905" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.165013 -0.45348 0.449905 0.19791 -0.406594 0.45763" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.165013 -0.45348 0.449905 0.217406 -0.440416 0.492586" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.165013 -0.45348 0.449905 0.195644 -0.413336 0.490367" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0876276 -0.487895 0.419842 0.177674 -0.504395 0.473588" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.177674 -0.504395 0.473588 0.23017 -0.523683 0.512158" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.177674 -0.504395 0.473588 0.222948 -0.521237 0.526299" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.297356 0.00500656 -0.413591 0.553918" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.00500656 -0.413591 0.553918 -0.0503013 -0.358269 0.699197" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0503013 -0.358269 0.699197 -0.0487798 -0.353801 0.717433" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0503013 -0.358269 0.699197 -0.0607404 -0.355687 0.719994" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.00500656 -0.413591 0.553918 0.0474092 -0.331524 0.64543" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.297356 -0.0974321 -0.501441 0.452306" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0974321 -0.501441 0.452306 -0.218198 -0.488942 0.508196" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.218198 -0.488942 0.508196 -0.277772 -0.434346 0.544001" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.218198 -0.488942 0.508196 -0.292785 -0.458035 0.515567" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0974321 -0.501441 0.452306 -0.192422 -0.53884 0.547755" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.192422 -0.53884 0.547755 -0.236438 -0.584651 0.608461" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.192422 -0.53884 0.547755 -0.251359 -0.604111 0.615538" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.297356 -0.0411911 -0.619672 0.431183" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0411911 -0.619672 0.431183 -0.15707 -0.652876 0.505264" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.15707 -0.652876 0.505264 -0.217251 -0.638406 0.574925" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.15707 -0.652876 0.505264 -0.197615 -0.671293 0.58247" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0411911 -0.619672 0.431183 -0.0296664 -0.749862 0.478929" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0296664 -0.749862 0.478929 -0.0799675 -0.830473 0.505001" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0296664 -0.749862 0.478929 0.0102993 -0.814952 0.529521" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0296664 -0.749862 0.478929 -0.0171854 -0.841436 0.479646" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0411911 -0.619672 0.431183 -0.146694 -0.628814 0.504207" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.146694 -0.628814 0.504207 -0.209446 -0.595011 0.544779" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.146694 -0.628814 0.504207 -0.196233 -0.608626 0.570039" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.146694 -0.628814 0.504207 -0.20427 -0.65697 0.549799" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.297356 0.0853355 -0.6307 0.491506" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0853355 -0.6307 0.491506 0.189657 -0.766374 0.549012" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.189657 -0.766374 0.549012 0.257513 -0.797903 0.632184" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.189657 -0.766374 0.549012 0.259405 -0.87561 0.55901" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0853355 -0.6307 0.491506 0.194213 -0.626357 0.645809" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.194213 -0.626357 0.645809 0.27634 -0.653666 0.727723" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.194213 -0.626357 0.645809 0.226069 -0.619383 0.776709" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.0503013 -0.358269 0.699197 -0.0319842 -0.370176 0.691677" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.10864 0.0377093 0.001" pos="-0.174872 -0.692711 0.663631" quat="0.777921 -0.0946015 -0.565297 -0.257544" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.116036 0.0458242 0.001" pos="-0.17006 -0.756294 0.492483" quat="0.0422174 0.0239975 -0.201663 0.978251" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0752055 0.0303612 0.001" pos="-0.211649 -0.727311 0.548101" quat="0.538761 0.00818084 -0.253417 -0.803399" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0686098 0.0292265 0.001" pos="-0.181228 -0.594717 0.63438" quat="0.815245 0.186498 -0.365361 0.408784" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.063676 0.0194202 0.001" pos="0.256394 -0.467571 0.55789" quat="0.824635 0.0809549 -0.325471 0.455512" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0672746 0.0258191 0.001" pos="0.165775 -0.340344 0.485841" quat="0.522808 0.232036 0.0258522 0.819855" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0947351 0.0372264 0.001" pos="-0.210498 -0.485732 0.534833" quat="0.681001 -0.177327 -0.115973 0.700958" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0807177 0.0273622 0.001" pos="-0.0850023 -0.896639 0.440718" quat="0.379366 0.0427441 0.444726 -0.81023" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.112174 0.044706 0.001" pos="0.335176 -0.672351 0.753205" quat="0.905372 -0.370251 0.0575161 -0.199769" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0989836 0.0313553 0.001" pos="0.268438 -0.91187 0.457238" quat="0.745533 -0.155575 0.626014 -0.16758" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0677423 0.0295667 0.001" pos="0.288392 -0.508472 0.482383" quat="0.965376 0.163176 0.202401 0.0213717" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0430595 0.0183243 0.001" pos="0.00481043 -0.390047 0.646935" quat="0.0804722 -0.579285 0.059704 -0.808943" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0931574 0.0366831 0.001" pos="0.153816 -0.308891 0.472043" quat="0.543998 -0.0148958 -0.145107 0.82631" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0605162 0.0225479 0.001" pos="0.103926 -0.376727 0.627036" quat="0.871765 -0.468369 -0.0477541 -0.135555" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0962311 0.0428278 0.001" pos="-0.0117075 -0.23808 0.636694" quat="0.463403 -0.144969 -0.18922 0.853486" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0720761 0.0259564 0.001" pos="-0.257329 -0.642578 0.521711" quat="0.109942 -0.0735075 0.0953867 0.986616" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0637418 0.0222821 0.001" pos="0.161805 -0.673181 0.747903" quat="0.405989 -0.167013 -0.210198 -0.873554" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0617111 0.0239326 0.001" pos="-0.189748 -0.52977 0.572528" quat="0.732686 0.227695 -0.0843173 0.63578" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0949271 0.0353108 0.001" pos="-0.171082 -0.747055 0.59366" quat="0.781482 0.0185125 -0.308549 -0.541978" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0944349 0.0404995 0.001" pos="-0.358444 -0.482867 0.506173" quat="0.165019 0.0524899 0.390296 -0.904258" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0807466 0.02962 0.001" pos="0.249785 -0.608694 0.504328" quat="0.791459 -0.186949 0.239082 -0.530549" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0786591 0.0326012 0.001" pos="-0.367724 -0.514087 0.511764" quat="0.31435 0.0335262 -0.0365216 -0.948012" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.051085 0.0216271 0.001" pos="0.19939 -0.679141 0.769255" quat="0.511742 -0.311743 0.104623 -0.79372" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0743327 0.0334053 0.001" pos="-0.0566641 -0.844949 0.408881" quat="0.455675 0.318694 0.332718 -0.761638" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0698694 0.0217877 0.001" pos="-0.281948 -0.636259 0.529131" quat="0.26174 0.065977 0.111129 -0.956446" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0897991 0.0331214 0.001" pos="-0.220571 -0.732064 0.486415" quat="0.531063 0.182967 0.128726 -0.817267" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116902 0.0458936 0.001" pos="0.362932 -0.873377 0.483311" quat="0.954239 0.0148333 0.297556 -0.0258725" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124955 0.05 0.001" pos="-0.0873871 -0.897499 0.565114" quat="0.358142 -0.236226 0.118729 -0.895452" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0574657 0.0184807 0.001" pos="-0.338402 -0.467293 0.545417" quat="0.194 0.00938524 -0.232606 -0.95298" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.062411 0.0211339 0.001" pos="0.22022 -0.86039 0.63622" quat="0.494399 -0.353666 0.219484 -0.763097" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.122564 0.05 0.001" pos="0.103042 -0.228176 0.5754" quat="0.840356 -0.00690499 0.288753 0.458667" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.124618 0.0484817 0.001" pos="0.17655 -0.297713 0.608301" quat="0.90218 0.391064 0.167654 0.0709368" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.107841 0.0438463 0.001" pos="-0.0524554 -0.846709 0.373479" quat="0.393354 0.479218 0.15827 -0.768488" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124405 0.0497314 0.001" pos="-0.288545 -0.529838 0.530858" quat="0.438667 0.17597 0.573553 0.669061" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0642133 0.0230256 0.001" pos="0.261482 -0.886098 0.486765" quat="0.774219 0.0619441 0.54738 -0.311646" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0932597 0.0361303 0.001" pos="-0.0263759 -0.313711 0.721258" quat="0.0935939 0.392712 0.00998926 0.914832" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100927 0.0305703 0.001" pos="-0.272292 -0.340486 0.482481" quat="0.676666 -0.179086 0.179239 0.691321" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0521172 0.0229399 0.001" pos="-0.309755 -0.433642 0.56643" quat="0.420252 0.316388 -0.336338 0.781129" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0906027 0.0375048 0.001" pos="-0.178591 -0.57271 0.648009" quat="0.780121 0.272865 -0.270952 0.493498" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0698943 0.0247189 0.001" pos="0.231367 -0.604803 0.503794" quat="0.682722 0.303089 -0.255198 -0.613923" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0912292 0.040428 0.001" pos="-0.288974 -0.469086 0.627266" quat="0.057914 -0.567005 0.00658419 -0.82165" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108855 0.0412442 0.001" pos="0.33798 -0.825143 0.499329" quat="0.973484 -0.0157009 0.228201 0.00267331" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0910958 0.0275631 0.001" pos="0.281259 -0.485183 0.432379" quat="0.959492 -0.0280528 0.249803 0.127227" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.069737 0.0261276 0.001" pos="-0.184495 -0.597977 0.612867" quat="0.522386 0.495675 0.0944143 0.687391" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0910891 0.0405088 0.001" pos="0.15715 -0.339111 0.39757" quat="0.602856 0.0300284 0.479291 0.637137" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.105359 0.0422318 0.001" pos="-0.00407652 -0.86862 0.55958" quat="0.820674 -0.129168 -0.279511 -0.481335" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0885765 0.0340635 0.001" pos="0.26598 -0.524319 0.478304" quat="0.858834 -0.288486 0.133335 -0.40175" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.063725 0.0208844 0.001" pos="0.180585 -0.672734 0.812522" quat="0.335622 -0.313819 0.142082 -0.876749" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.10553 0.0362021 0.001" pos="-0.247759 -0.676455 0.538899" quat="0.61709 0.11301 0.196735 -0.753474" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.121505 0.05 0.001" pos="-0.290279 -0.587958 0.479428" quat="0.232431 -0.0557521 0.705308 0.667389" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0510589 0.0207746 0.001" pos="-0.197041 -0.631101 0.629628" quat="0.83391 0.290923 -0.336225 -0.326973" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0405344 0.015 0.001" pos="0.264894 -0.701555 0.753408" quat="0.571047 -0.266192 -0.0435381 -0.77534" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101452 0.0319387 0.001" pos="0.243684 -0.950102 0.470891" quat="0.586797 0.296934 0.293738 -0.693698" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0742271 0.0288171 0.001" pos="-0.181246 -0.540118 0.480025" quat="0.623111 -0.0827647 0.210072 0.748834" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.109645 0.0484926 0.001" pos="-0.345131 -0.471298 0.409085" quat="0.104252 0.470883 0.129373 -0.866408" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0958537 0.0321114 0.001" pos="-0.281659 -0.563062 0.530758" quat="0.32457 -0.273261 -0.228952 0.876107" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0803536 0.026779 0.001" pos="0.129047 -0.360228 0.616945" quat="0.989719 0.142442 -0.00709484 -0.0107386" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0702009 0.0219215 0.001" pos="0.233906 -0.948285 0.595443" quat="0.588248 0.0657815 -0.43905 -0.675923" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0526677 0.0170901 0.001" pos="-0.315721 -0.510186 0.521575" quat="0.30154 -0.0805 0.0298723 -0.949579" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.109647 0.0342312 0.001" pos="-0.275338 -0.745521 0.601182" quat="0.4638 -0.227784 0.183607 -0.836237" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0570291 0.0246725 0.001" pos="0.210379 -0.588897 0.543632" quat="0.605133 0.247876 -0.470221 -0.592675" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.118466 0.0440228 0.001" pos="0.216393 -0.647455 0.836649" quat="-0.147223 0.565852 0.206215 0.78461" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0934384 0.0339569 0.001" pos="0.213264 -0.452084 0.606436" quat="0.659023 0.195069 -0.414084 0.596801" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113508 0.0496071 0.001" pos="0.187671 -0.820743 0.732007" quat="-0.11142 -0.496185 0.380923 -0.772194" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0687398 0.0261666 0.001" pos="0.229324 -0.698494 0.768754" quat="0.450703 -0.361148 -0.154106 -0.80168" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0762606 0.0246868 0.001" pos="0.299707 -0.672338 0.782538" quat="0.933983 0.182207 -0.100026 -0.290639" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.095849 0.0415499 0.001" pos="0.104845 -0.820178 0.481214" quat="0.789854 -0.581518 0.191195 0.0375717" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0631656 0.027091 0.001" pos="-0.20386 -0.598132 0.617803" quat="0.0898853 0.690794 -0.0822935 0.712707" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0755782 0.031929 0.001" pos="0.323552 -0.878142 0.498502" quat="0.926722 -0.114797 0.35778 -0.00100222" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0697549 0.0249654 0.001" pos="0.184016 -0.551942 0.80615" quat="0.486778 0.12233 -0.14241 0.853113" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0443849 0.0197434 0.001" pos="0.0385979 -0.282372 0.616856" quat="0.6345 -0.217244 0.0441122 0.740452" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0598748 0.0256869 0.001" pos="-0.285209 -0.642082 0.543709" quat="0.0596119 0.206485 0.159293 -0.963554" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0602042 0.0184908 0.001" pos="-0.211656 -0.672924 0.600092" quat="0.505766 -0.327478 0.0308891 -0.797499" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0502352 0.0157113 0.001" pos="0.0514975 -0.273058 0.616782" quat="0.569022 -0.455575 -0.149069 0.668164" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.07923 0.0334929 0.001" pos="0.271695 -0.455377 0.474455" quat="0.863888 -0.489559 0.0356949 -0.112942" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0505553 0.0198325 0.001" pos="-0.247635 -0.686171 0.546598" quat="0.357061 0.0414214 0.04618 -0.932019" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0625335 0.026934 0.001" pos="0.038141 -0.847612 0.469267" quat="0.819392 0.260531 0.238357 -0.451559" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0697192 0.0260489 0.001" pos="-0.291962 -0.624454 0.537494" quat="-0.0240669 -0.241852 -0.427145 0.870905" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.079093 0.0331926 0.001" pos="0.317104 -0.576231 0.762301" quat="0.845634 0.0390026 -0.194428 0.49556" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0811268 0.033347 0.001" pos="0.116207 -0.379087 0.681059" quat="0.80749 0.486683 -0.331776 -0.0319862" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0634903 0.0208015 0.001" pos="-0.348789 -0.465182 0.556902" quat="0.175556 -0.129569 0.231555 -0.948037" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0670063 0.0301088 0.001" pos="0.163756 -0.558055 0.709461" quat="0.510761 -0.0229969 -0.369256 0.776044" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115536 0.0384672 0.001" pos="0.285119 -0.388357 0.362228" quat="0.890233 -0.203784 0.372977 0.163846" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0784629 0.0326414 0.001" pos="-0.213156 -0.705707 0.639649" quat="0.649108 -0.317124 -0.211874 -0.65818" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0461388 0.015 0.001" pos="0.268467 -0.547111 0.472441" quat="0.818254 0.415168 0.195492 -0.346234" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0473183 0.015 0.001" pos="0.289082 -0.677838 0.668208" quat="0.908326 0.14242 0.206251 -0.334844" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0709753 0.0317401 0.001" pos="0.308624 -0.636841 0.770983" quat="0.847742 -0.520871 0.0461067 -0.0888902" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0847716 0.0371813 0.001" pos="-0.302082 -0.434472 0.640765" quat="-0.134666 -0.600032 0.173684 -0.769195" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.107848 0.0465463 0.001" pos="0.0565585 -0.292977 0.718264" quat="0.917761 -0.297115 -0.105723 0.24137" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0940989 0.0375278 0.001" pos="-0.11301 -0.627009 0.622362" quat="0.876973 -0.12006 -0.450678 0.115731" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0876135 0.0348298 0.001" pos="-0.119507 -0.735653 0.5769" quat="0.819581 -0.281514 -0.100143 -0.488885" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0570303 0.0216496 0.001" pos="-0.297516 -0.618641 0.56648" quat="0.200727 0.269391 0.0519941 -0.940443" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0516221 0.0198139 0.001" pos="-0.0598349 -0.844032 0.554795" quat="0.643944 -0.372065 -0.320119 -0.586879" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0818933 0.0280416 0.001" pos="0.304096 -0.852758 0.486366" quat="0.858147 0.327014 0.342259 -0.198758" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0594762 0.0262144 0.001" pos="0.208397 -0.378888 0.392401" quat="0.663137 -0.404456 0.31667 0.544412" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0725512 0.0224716 0.001" pos="-0.179318 -0.733044 0.533602" quat="0.668094 -0.250276 0.228379 -0.662462" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.119167 0.036371 0.001" pos="0.120968 -0.76014 0.544707" quat="0.936557 -0.304957 -0.159826 0.0657094" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0445665 0.015 0.001" pos="0.280062 -0.814211 0.543266" quat="0.980396 0.176157 0.0882755 0.000530754" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0776559 0.0248802 0.001" pos="0.1334 -0.609511 0.769893" quat="0.158107 0.206781 -0.356621 0.897254" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.081125 0.0283526 0.001" pos="0.0800208 -0.762374 0.499131" quat="0.993431 -0.0996225 -0.01722 0.0536159" material="leaf"/>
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
    <body name="avocado" pos="-0.0252171 -0.366977 0.598642" quat="0.999233 -0.0354298 0.0167059 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179868 0.0179868 0.0220447" pos="0 0 -0.00121225" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167827 0.0167827 0.0216627" pos="0 0 0.00159419" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0212569 -0.00109618 -0.00108556 0.0449371" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00109618 -0.00108556 0.0449371 -0.00438472 -0.00434223 0.0686172" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00438472 -0.00434223 0.0686172 -0.00986563 -0.00977001 0.0922973" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0110423 -0.104516 0.574218" xyaxes="-0.985087 0.172057 0 0.00261735 0.0149853 0.999884" fovy="69.4"/>
  </worldbody>
</mujoco>
