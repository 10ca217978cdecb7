<mujoco model="hard-v1-139">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279168" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279168 0.0351677 -0.6642 0.479663" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0351677 -0.6642 0.479663 0.149191 -0.775911 0.560415" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.149191 -0.775911 0.560415 0.272179 -0.816421 0.597947" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.149191 -0.775911 0.560415 0.178747 -0.877851 0.60091" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0351677 -0.6642 0.479663 0.0528662 -0.697415 0.683697" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0528662 -0.697415 0.683697 0.0997671 -0.748004 0.810375" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0528662 -0.697415 0.683697 0.113852 -0.730498 0.808827" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0351677 -0.6642 0.479663 0.105331 -0.796078 0.542821" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.105331 -0.796078 0.542821 0.105409 -0.888033 0.618802" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.105331 -0.796078 0.542821 0.160686 -0.878837 0.543512" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.105331 -0.796078 0.542821 0.121193 -0.901367 0.565728" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.279168 0.0811575 -0.522452 0.458364" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0811575 -0.522452 0.458364 0.190089 -0.545053 0.5293" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.190089 -0.545053 0.5293 0.262807 -0.516723 0.556443" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.190089 -0.545053 0.5293 0.23158 -0.568611 0.614694" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.190089 -0.545053 0.5293 0.252638 -0.588563 0.555499" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0811575 -0.522452 0.458364 0.103781 -0.55371 0.590681" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.103781 -0.55371 0.590681 0.103553 -0.605226 0.687909" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.103781 -0.55371 0.590681 0.132051 -0.590449 0.682399" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.103781 -0.55371 0.590681 0.123769 -0.524482 0.69021" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0811575 -0.522452 0.458364 0.088049 -0.522138 0.577208" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.088049 -0.522138 0.577208 0.0732452 -0.550142 0.662945" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.088049 -0.522138 0.577208 0.0839619 -0.532155 0.655617" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.088049 -0.522138 0.577208 0.0742241 -0.486506 0.640869" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.279168 0.018874 -0.473747 0.435134" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.018874 -0.473747 0.435134 0.0245763 -0.482666 0.549583" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0245763 -0.482666 0.549583 0.0112358 -0.502723 0.620768" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0245763 -0.482666 0.549583 0.0610619 -0.478778 0.612072" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0245763 -0.482666 0.549583 0.0160122 -0.436924 0.625444" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.018874 -0.473747 0.435134 0.0673853 -0.459429 0.549955" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0673853 -0.459429 0.549955 0.0531003 -0.444488 0.623874" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0673853 -0.459429 0.549955 0.125506 -0.414168 0.603182" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0673853 -0.459429 0.549955 0.0618178 -0.435352 0.629979" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.018874 -0.473747 0.435134 -0.0227198 -0.439517 0.549069" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0227198 -0.439517 0.549069 -0.0668802 -0.39225 0.593359" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0227198 -0.439517 0.549069 -0.0566391 -0.440415 0.621596" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.279168 -0.081375 -0.551608 0.475103" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.081375 -0.551608 0.475103 -0.178364 -0.612853 0.575531" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.178364 -0.612853 0.575531 -0.198219 -0.635585 0.674898" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.178364 -0.612853 0.575531 -0.224156 -0.668365 0.645695" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.178364 -0.612853 0.575531 -0.223318 -0.67093 0.653611" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.081375 -0.551608 0.475103 -0.162057 -0.61291 0.57335" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.162057 -0.61291 0.57335 -0.182958 -0.640675 0.667335" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.162057 -0.61291 0.57335 -0.246244 -0.649478 0.611371" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="-0.081375 -0.551608 0.475103 -0.131506 -0.494016 0.592282" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.131506 -0.494016 0.592282 -0.18509 -0.44831 0.640552" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.131506 -0.494016 0.592282 -0.13298 -0.447719 0.66906" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.131506 -0.494016 0.592282 -0.181098 -0.426571 0.646302" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0618178 -0.435352 0.629979 0.0313006 -0.401191 0.634662" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.108669 0.0456426 0.001" pos="-0.319962 -0.672566 0.584202" quat="0.097739 0.158283 -0.045064 -0.98151" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0899245 0.0306027 0.001" pos="0.151426 -0.827526 0.795299" quat="0.787282 -0.243388 0.240466 -0.512958" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0687056 0.0307855 0.001" pos="0.0159657 -0.43437 0.615363" quat="0.362295 -0.113971 0.0310962 0.924546" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0668287 0.0296007 0.001" pos="0.0905279 -0.926552 0.55076" quat="0.609424 0.194479 0.209573 -0.739499" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.106083 0.0352809 0.001" pos="-0.315692 -0.646371 0.664268" quat="0.0587346 -0.0073565 -0.100121 -0.993213" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.117195 0.0399464 0.001" pos="0.169989 -0.407068 0.661991" quat="0.739229 -0.374407 -0.200043 0.522821" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0726988 0.0268427 0.001" pos="0.292423 -0.561336 0.614838" quat="0.834878 -0.250494 -0.330945 -0.361535" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0761179 0.0316429 0.001" pos="0.0489525 -0.740453 0.872005" quat="0.14165 -0.351859 -0.207732 -0.901653" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0964597 0.0322347 0.001" pos="0.129268 -0.632974 0.610597" quat="0.84075 -0.0245806 -0.00693387 -0.540821" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0733585 0.0310405 0.001" pos="0.113936 -0.488822 0.670143" quat="0.902792 -0.170937 -0.229182 -0.321285" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.108175 0.0337373 0.001" pos="0.110464 -0.651428 0.671223" quat="0.779416 0.00949967 -0.0888354 -0.620103" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0762818 0.0274718 0.001" pos="0.0268829 -0.773673 0.858485" quat="0.0721832 -0.311533 0.244379 -0.915432" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.115007 0.05 0.001" pos="-0.312361 -0.65311 0.668866" quat="0.0470885 -0.0104974 0.0965678 -0.994156" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.12186 0.0370717 0.001" pos="0.28593 -0.857406 0.532201" quat="0.99897 0.00845242 0.0410084 0.0174902" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.124668 0.0483498 0.001" pos="0.265022 -0.80146 0.645788" quat="0.945247 -0.100266 -0.297903 -0.0877927" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0536042 0.0202579 0.001" pos="-0.204421 -0.61919 0.680207" quat="0.711413 -0.0261978 -0.657774 0.246045" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0800124 0.034398 0.001" pos="0.226358 -0.589524 0.678261" quat="0.955859 0.293654 0.00967471 -0.00278397" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.109739 0.0459859 0.001" pos="0.129571 -0.39861 0.626409" quat="0.94922 0.209822 -0.0479906 0.229463" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0774523 0.0344716 0.001" pos="0.27115 -0.633721 0.482324" quat="0.804265 0.159725 0.367238 -0.43907" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0659722 0.0271761 0.001" pos="-0.137141 -0.362432 0.643833" quat="0.818271 -0.266674 -0.177819 0.477178" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.106828 0.0461181 0.001" pos="0.016917 -0.510349 0.683191" quat="0.883584 -0.0216641 -0.328008 -0.333498" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120717 0.0417336 0.001" pos="-0.308155 -0.677841 0.64451" quat="0.114146 0.110224 -0.573945 -0.803373" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0471495 0.0152912 0.001" pos="-0.269802 -0.62903 0.561618" quat="0.219947 -0.266862 0.395537 0.850857" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0483876 0.0175682 0.001" pos="0.0666879 -0.882466 0.668679" quat="0.183017 0.401338 -0.279487 0.85283" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0704845 0.0265546 0.001" pos="0.0687786 -0.3765 0.604577" quat="0.893807 0.0414038 0.0773931 0.439778" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0951009 0.0400317 0.001" pos="0.0393676 -0.67454 0.636965" quat="0.443119 -0.10855 0.359727 -0.813916" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.112899 0.0370961 0.001" pos="-0.165483 -0.459027 0.588187" quat="0.16172 -0.0996296 0.226988 -0.955195" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0868343 0.0351999 0.001" pos="-0.156065 -0.44773 0.601387" quat="0.0632311 0.082719 0.292178 -0.950679" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0832167 0.0352257 0.001" pos="-0.126155 -0.366316 0.701048" quat="0.794192 0.385956 -0.132041 0.450402" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0703511 0.0245678 0.001" pos="0.14442 -0.939205 0.553445" quat="0.391768 0.384314 -0.110988 -0.828554" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0554003 0.0201458 0.001" pos="-0.248089 -0.719273 0.620397" quat="0.69374 0.0749542 -0.16765 -0.69642" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.120587 0.0369043 0.001" pos="-0.233029 -0.600661 0.757234" quat="0.517646 0.422083 -0.302963 0.679781" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.123395 0.0418456 0.001" pos="0.218864 -0.70218 0.604842" quat="0.685295 -0.116572 0.085781 -0.713739" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109035 0.0424773 0.001" pos="0.210429 -0.903344 0.538507" quat="0.673038 -0.400066 0.448272 -0.4313" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0701059 0.0283251 0.001" pos="0.138316 -0.915479 0.595235" quat="0.676028 -0.179671 -0.276604 -0.658934" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105474 0.0451772 0.001" pos="0.195877 -0.903157 0.716904" quat="0.641974 -0.399933 -0.46594 -0.459155" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0933315 0.0402663 0.001" pos="0.0341471 -0.403223 0.654031" quat="0.912384 0.0417882 -0.353631 0.201875" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0420834 0.0173451 0.001" pos="0.155524 -0.761752 0.788689" quat="0.925871 0.179558 0.073402 -0.324244" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0824788 0.0351134 0.001" pos="0.0222388 -0.528733 0.661986" quat="0.580489 -0.0688046 -0.245087 -0.773454" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0644815 0.0213667 0.001" pos="0.235494 -0.642123 0.593032" quat="0.726751 0.224724 -0.160078 -0.629052" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123986 0.0480502 0.001" pos="-0.328128 -0.686673 0.564283" quat="0.174601 0.179249 0.137644 -0.958352" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105086 0.0363881 0.001" pos="0.0813098 -0.662603 0.890534" quat="0.650717 0.0796722 -0.467854 0.592732" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0930839 0.037215 0.001" pos="0.179653 -0.89726 0.484094" quat="0.633632 0.636853 0.0780574 -0.432246" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.063656 0.0283877 0.001" pos="0.105964 -0.912781 0.62843" quat="0.332987 -0.563098 -0.0261725 -0.755881" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110118 0.0470289 0.001" pos="0.346632 -0.583745 0.47353" quat="0.905102 -0.243186 0.331559 0.10826" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0689788 0.0294311 0.001" pos="0.0618557 -0.640008 0.60448" quat="0.493374 0.0857599 0.0230895 -0.865271" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0873622 0.0333658 0.001" pos="0.0725565 -0.963903 0.500907" quat="0.395132 0.326035 0.0972333 -0.853298" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0615114 0.0268826 0.001" pos="-0.287994 -0.695402 0.613326" quat="0.207032 0.199892 0.102335 -0.952212" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0626106 0.0244266 0.001" pos="0.087903 -0.550081 0.624858" quat="0.772362 0.283863 -0.294555 -0.485918" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101925 0.0388916 0.001" pos="-0.110776 -0.705711 0.708175" quat="0.884348 -0.303082 -0.0399939 -0.352803" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.113679 0.038986 0.001" pos="0.00534359 -0.315983 0.585045" quat="0.66503 -0.123021 0.0854175 0.731646" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0610043 0.0239876 0.001" pos="-0.24879 -0.486039 0.657744" quat="0.282237 -0.0359202 -0.284207 -0.915575" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0668671 0.0236411 0.001" pos="0.180245 -0.602697 0.716443" quat="0.876607 0.447159 -0.15062 0.0944562" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.11223 0.0474012 0.001" pos="0.0167758 -0.378832 0.676042" quat="0.43919 0.369771 0.0977431 0.812913" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0522711 0.0163821 0.001" pos="0.29769 -0.56366 0.603275" quat="0.991831 -0.0874098 0.0816652 0.0442979" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0727601 0.0314238 0.001" pos="-0.192436 -0.48332 0.722907" quat="0.295452 -0.27197 -0.219996 -0.889012" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0570832 0.0245322 0.001" pos="0.0623546 -0.493467 0.70376" quat="0.138907 0.25943 0.448318 0.844045" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.048162 0.0201726 0.001" pos="0.0465182 -0.841896 0.577214" quat="0.122466 -0.138756 0.265594 -0.946155" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.113555 0.03846 0.001" pos="-0.00650953 -0.392672 0.607025" quat="0.417944 -0.103186 0.08573 0.898513" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107854 0.0474158 0.001" pos="-0.142255 -0.756348 0.674829" quat="0.807251 0.118334 -0.120679 -0.56549" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0627521 0.019395 0.001" pos="0.0874515 -0.415096 0.644252" quat="0.970541 -0.125935 -0.156441 0.133101" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0807675 0.0355526 0.001" pos="-0.0462482 -0.313027 0.552619" quat="0.74438 0.0076639 0.220073 0.630402" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0407024 0.015 0.001" pos="0.105213 -0.377395 0.567878" quat="0.707061 -0.0993998 0.102177 0.692636" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0629497 0.0272975 0.001" pos="-0.00514114 -0.395564 0.63307" quat="0.25887 0.0590371 0.140902 0.953755" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0998527 0.0410955 0.001" pos="0.345792 -0.534358 0.59519" quat="0.871216 -0.382775 -0.265991 0.153995" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0736618 0.0225424 0.001" pos="0.126701 -0.328959 0.578711" quat="0.573587 -0.42159 -0.243574 0.658735" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117086 0.0484261 0.001" pos="0.133109 -0.453228 0.671279" quat="0.952009 -0.169687 -0.246781 -0.0631199" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0834832 0.0300961 0.001" pos="0.0235416 -0.350954 0.605677" quat="0.523571 0.157994 0.291755 0.784723" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0653186 0.0247265 0.001" pos="-0.0550956 -0.530706 0.588749" quat="0.231397 -0.0118396 0.140714 -0.962556" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0407943 0.015 0.001" pos="-0.0363077 -0.387412 0.600287" quat="0.695593 0.17388 -0.0688557 0.693668" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0842347 0.0287426 0.001" pos="-0.163253 -0.675556 0.729007" quat="0.83282 -0.305551 -0.413948 -0.204196" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.076248 0.0262372 0.001" pos="-0.172504 -0.378581 0.573653" quat="0.612069 -0.254943 0.15399 0.732573" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0479257 0.015 0.001" pos="0.150387 -0.64708 0.684102" quat="0.931896 -0.0608573 0.0555219 -0.353246" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.113535 0.0416257 0.001" pos="-0.244801 -0.752423 0.652879" quat="0.475962 -0.181368 0.407062 -0.758199" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0963207 0.0410026 0.001" pos="0.191949 -0.805226 0.782201" quat="0.858454 -0.337387 0.253776 -0.291246" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0685795 0.0308535 0.001" pos="0.303365 -0.536081 0.534332" quat="0.972872 -0.019273 0.0640415 0.221467" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.097037 0.0402038 0.001" pos="0.0484216 -0.419165 0.685479" quat="0.814971 0.0421294 -0.329826 0.474618" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0751105 0.0308751 0.001" pos="0.190016 -0.583797 0.652021" quat="0.827573 -0.542313 -0.0801851 -0.120786" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0602218 0.0196899 0.001" pos="0.0924015 -0.491621 0.667654" quat="0.81582 -0.190196 -0.217539 -0.500939" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.102499 0.0395194 0.001" pos="-0.276817 -0.553618 0.56392" quat="0.307769 -0.0847523 0.00186055 0.947677" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0685401 0.0297375 0.001" pos="0.0545983 -0.541781 0.700353" quat="0.616619 0.0481453 -0.61552 -0.488466" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.097355 0.0345853 0.001" pos="0.16963 -0.51204 0.680198" quat="0.946339 -0.0423862 -0.314708 -0.0600371" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0594683 0.0185544 0.001" pos="0.180485 -0.604252 0.654474" quat="0.290808 -0.278457 -0.0821514 -0.911671" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.100412 0.0316648 0.001" pos="0.116895 -0.440507 0.68094" quat="0.967859 0.00421517 -0.251104 -0.013357" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0427624 0.015 0.001" pos="0.0288993 -0.514817 0.634102" quat="0.191277 0.123043 -0.0186164 0.973615" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0961614 0.0318208 0.001" pos="0.128123 -0.927213 0.524784" quat="0.474772 0.297843 0.0836169 -0.823947" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0953802 0.0411376 0.001" pos="0.0425308 -0.695632 0.670973" quat="0.369663 0.294837 -0.413199 -0.778259" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.102866 0.0385355 0.001" pos="-0.245048 -0.376807 0.568548" quat="0.16331 -0.467952 -0.374762 0.783521" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.111824 0.0448673 0.001" pos="-0.303334 -0.734402 0.584378" quat="0.324144 0.227933 0.0499485 -0.916778" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0497299 0.0165536 0.001" pos="-0.12444 -0.662022 0.670411" quat="0.924301 0.252467 -0.235351 -0.162907" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0984044 0.0440046 0.001" pos="-0.0370403 -0.467196 0.639494" quat="0.0878946 0.0156253 0.166759 0.981948" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0741277 0.0292442 0.001" pos="0.0824809 -0.919713 0.495228" quat="0.474985 0.295129 0.250833 -0.790171" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0579727 0.0212699 0.001" pos="0.173837 -0.444137 0.563329" quat="0.97223 0.146868 0.134534 -0.122879" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118366 0.0456592 0.001" pos="0.231437 -0.616805 0.702904" quat="0.973364 -0.178488 -0.104964 -0.0984221" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0524349 0.0188554 0.001" pos="0.0587174 -0.662263 0.774347" quat="0.574966 0.222618 -0.305519 0.725612" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.121057 0.0371226 0.001" pos="0.190553 -0.463508 0.704988" quat="0.94352 -0.0385223 -0.202874 0.25909" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0697524 0.0279366 0.001" pos="0.118201 -0.928313 0.632067" quat="0.377588 -0.0153254 -0.454056 -0.806861" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0532251 0.0234103 0.001" pos="0.0192036 -0.518871 0.654816" quat="0.204981 -0.188595 -0.0471122 -0.959268" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0987812 0.0421043 0.001" pos="0.111789 -0.900563 0.671821" quat="0.398985 -0.289797 -0.322668 -0.807907" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0828367 0.0280426 0.001" pos="0.114264 -0.482495 0.718566" quat="0.721452 0.430987 -0.10335 0.53205" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0547559 0.0175341 0.001" pos="0.254341 -0.848309 0.539726" quat="0.728725 0.399411 0.144979 -0.53704" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0652626 0.0241193 0.001" pos="0.113929 -0.514913 0.565453" quat="0.960452 -0.137791 0.131577 -0.203059" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0694085 0.0235883 0.001" pos="0.17328 -0.909111 0.581367" quat="0.948147 -0.0564703 0.113679 -0.291386" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.110895 0.0477904 0.001" pos="0.0344302 -0.327217 0.574334" quat="0.74972 -0.0574347 0.129427 0.646429" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110654 0.0476353 0.001" pos="-0.101577 -0.584547 0.731336" quat="0.933963 0.0622705 -0.270419 0.225187" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0880121 0.0383116 0.001" pos="-0.228149 -0.576259 0.67809" quat="0.466851 0.333745 -0.284279 0.768017" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0441264 0.0166622 0.001" pos="-0.207169 -0.720527 0.629496" quat="0.76944 0.142676 0.000355923 -0.622579" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.061297 0.0215224 0.001" pos="-0.135861 -0.495498 0.728475" quat="0.693606 -0.00535557 -0.557846 -0.45573" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0807016 0.0308339 0.001" pos="0.326796 -0.581798 0.495386" quat="0.938882 -0.0770939 0.329202 0.0646761" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0496876 0.0160413 0.001" pos="0.109503 -0.561439 0.73515" quat="0.674371 0.302012 -0.263804 0.620016" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0423794 0.0182087 0.001" pos="0.132285 -0.643266 0.658036" quat="0.845066 -0.189246 0.202097 -0.45739" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.124101 0.05 0.001" pos="0.188493 -0.46931 0.658483" quat="0.971995 -0.061017 -0.199762 -0.107697" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.10017 0.0315398 0.001" pos="0.278963 -0.920702 0.569102" quat="0.77725 0.0424864 0.0971938 -0.620186" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104662 0.0397116 0.001" pos="0.208416 -0.791954 0.786237" quat="0.929548 0.299876 0.0405514 -0.210644" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.10818 0.0329848 0.001" pos="-0.103633 -0.534173 0.742308" quat="0.775923 -0.124194 -0.420923 -0.453149" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0771234 0.0266049 0.001" pos="0.00608925 -0.580119 0.56769" quat="0.624425 -0.182915 0.25472 -0.715369" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0487269 0.0190563 0.001" pos="0.203589 -0.887891 0.65873" quat="0.832908 0.0342428 -0.54763 -0.0720649" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0526471 0.0232197 0.001" pos="0.162369 -0.431224 0.550882" quat="0.711384 0.662 0.178099 -0.154823" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.113793 0.0461979 0.001" pos="-0.15636 -0.318109 0.588505" quat="0.742935 -0.143539 0.144385 0.637649" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0451293 0.015 0.001" pos="-0.285712 -0.608425 0.606745" quat="0.33031 -0.0565522 -0.124797 0.933875" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.123806 0.05 0.001" pos="0.21539 -0.421774 0.674859" quat="0.807306 -0.423352 -0.139998 0.386563" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0979808 0.0319591 0.001" pos="0.0374886 -0.604062 0.740562" quat="0.0969433 -0.277219 -0.0931748 -0.951352" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.050486 0.0167267 0.001" pos="0.15192 -0.767978 0.774072" quat="0.920714 -0.114064 0.173023 -0.330663" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0553184 0.020821 0.001" pos="0.0397535 -0.773469 0.826257" quat="0.248175 -0.230531 -0.0328281 -0.940312" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0455021 0.015 0.001" pos="0.177656 -0.444147 0.609672" quat="0.964849 -0.00672 -0.0537907 -0.257152" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0994815 0.042453 0.001" pos="-0.104682 -0.720053 0.6925" quat="0.897649 0.188184 -0.198335 -0.345654" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0666287 0.0286882 0.001" pos="0.158332 -0.558585 0.676445" quat="0.918236 -0.335231 -0.0658019 -0.200334" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0624532 0.0273632 0.001" pos="0.218927 -0.63978 0.583779" quat="0.644228 0.106553 -0.474623 -0.590212" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0480925 0.015 0.001" pos="0.103849 -0.477284 0.622658" quat="0.482174 0.634519 0.143885 0.586678" material="leaf"/>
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
    <body name="avocado" pos="0.0275854 -0.375463 0.536518" quat="0.993223 0.113846 -0.0233911 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222942 0.0222942 0.0306269" pos="0 0 -0.00819809" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0162486 0.0162486 0.0280439" pos="0 0 0.010781" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.036825 0.000934267 -0.00032063 0.0582626" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000934267 -0.00032063 0.0582626 0.00373707 -0.00128252 0.0797002" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00373707 -0.00128252 0.0797002 0.0084084 -0.00288567 0.101138" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0592 -0.019917 0.588433" xyaxes="-0.99607 0.0885691 0 -0.0127474 -0.143361 0.989588" fovy="69.4"/>
  </worldbody>
</mujoco>
