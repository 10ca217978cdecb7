<mujoco model="hard-v2-226">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.281463" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.281463 0.0955292 -0.635649 0.498366" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0955292 -0.635649 0.498366 0.157757 -0.788508 0.618692" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.157757 -0.788508 0.618692 0.24798 -0.838095 0.719826" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.157757 -0.788508 0.618692 0.17731 -0.844928 0.726708" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.157757 -0.788508 0.618692 0.263766 -0.861964 0.682996" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0955292 -0.635649 0.498366 0.205601 -0.615826 0.627508" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.205601 -0.615826 0.627508 0.313845 -0.614065 0.682958" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.205601 -0.615826 0.627508 0.293772 -0.56532 0.67666" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.205601 -0.615826 0.627508 0.277079 -0.56849 0.700746" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0955292 -0.635649 0.498366 0.226805 -0.652857 0.594655" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.226805 -0.652857 0.594655 0.283666 -0.632973 0.706435" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.226805 -0.652857 0.594655 0.306195 -0.616744 0.663667" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.226805 -0.652857 0.594655 0.346219 -0.629108 0.62515" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.281463 0.102047 -0.491447 0.513751" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.102047 -0.491447 0.513751 0.130273 -0.384156 0.671435" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.130273 -0.384156 0.671435 0.121535 -0.344362 0.774825" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.130273 -0.384156 0.671435 0.147307 -0.353343 0.783227" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.130273 -0.384156 0.671435 0.17211 -0.329699 0.730659" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.102047 -0.491447 0.513751 0.244873 -0.47798 0.635327" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.244873 -0.47798 0.635327 0.301791 -0.437199 0.742559" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.244873 -0.47798 0.635327 0.346735 -0.417104 0.708458" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.281463 -0.00282038 -0.415094 0.473948" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.00282038 -0.415094 0.473948 -0.0341245 -0.392288 0.59614" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0341245 -0.392288 0.59614 -0.0356925 -0.408411 0.693792" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0341245 -0.392288 0.59614 -0.0243014 -0.360709 0.674666" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0341245 -0.392288 0.59614 -0.0288596 -0.374076 0.68388" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.00282038 -0.415094 0.473948 -0.0493569 -0.283837 0.561596" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.00282038 -0.415094 0.473948 0.0713518 -0.363113 0.614124" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0713518 -0.363113 0.614124 0.153513 -0.357999 0.697145" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0713518 -0.363113 0.614124 0.0804321 -0.325996 0.727521" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0713518 -0.363113 0.614124 0.161136 -0.306211 0.673588" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.281463 -0.0593127 -0.512006 0.514285" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0593127 -0.512006 0.514285 -0.145083 -0.449087 0.628445" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.145083 -0.449087 0.628445 -0.190691 -0.437319 0.713246" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.145083 -0.449087 0.628445 -0.167715 -0.413928 0.725056" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0593127 -0.512006 0.514285 -0.205404 -0.536987 0.637832" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.205404 -0.536987 0.637832 -0.334629 -0.529781 0.66684" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.205404 -0.536987 0.637832 -0.294183 -0.481919 0.704506" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.205404 -0.536987 0.637832 -0.340298 -0.517513 0.704415" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0593127 -0.512006 0.514285 -0.110914 -0.549108 0.676313" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.110914 -0.549108 0.676313 -0.184268 -0.609434 0.765561" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.110914 -0.549108 0.676313 -0.155424 -0.521913 0.782059" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.110914 -0.549108 0.676313 -0.169682 -0.583489 0.767618" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.281463 -0.0245078 -0.599643 0.478819" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="-0.0245078 -0.599643 0.478819 -0.0204785 -0.610118 0.645747" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0204785 -0.610118 0.645747 0.000711215 -0.589 0.746215" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0204785 -0.610118 0.645747 0.0144338 -0.561583 0.760612" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0204785 -0.610118 0.645747 -0.0357657 -0.577802 0.745696" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00848528" fromto="-0.0245078 -0.599643 0.478819 -0.103289 -0.715077 0.585381" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.006" fromto="-0.103289 -0.715077 0.585381 -0.196819 -0.796339 0.614377" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="-0.103289 -0.715077 0.585381 -0.195894 -0.756871 0.647131" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.003" fromto="-0.0269053 -0.36908 0.65385 0.000466174 -0.382429 0.655795" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0801803 0.0280613 0.001" pos="0.309778 -0.629648 0.725704" quat="0.701777 -0.516654 -0.16684 -0.46124" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0431165 0.0177453 0.001" pos="0.0271909 -0.605746 0.697856" quat="0.968791 0.0728506 -0.236319 -0.0170284" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0421512 0.0175985 0.001" pos="0.223872 -0.885071 0.732732" quat="0.492382 -0.320366 0.159462 -0.793409" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0696208 0.0240134 0.001" pos="0.348593 -0.555624 0.623326" quat="0.861708 -0.0893245 0.230695 0.443013" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0718036 0.0222586 0.001" pos="-0.245475 -0.630682 0.712492" quat="0.134189 0.277217 -0.142143 -0.940712" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0530044 0.0198549 0.001" pos="0.273963 -0.567355 0.721423" quat="0.653702 -0.036456 -0.209085 0.72638" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108884 0.0415814 0.001" pos="-0.00499992 -0.236842 0.737524" quat="0.39196 0.0394941 -0.0103904 0.919076" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0817311 0.0325778 0.001" pos="-0.161882 -0.520126 0.84029" quat="0.689884 0.25373 -0.325817 0.594579" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.115032 0.0351322 0.001" pos="-0.316932 -0.750864 0.6347" quat="0.176075 0.0844763 0.0265352 0.980386" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0868555 0.0361913 0.001" pos="-0.0857986 -0.48252 0.621942" quat="0.494421 -0.0566089 0.00951312 -0.867325" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113081 0.0396169 0.001" pos="0.0745915 -0.487846 0.730809" quat="0.879259 -0.150885 -0.0488536 0.449167" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.108886 0.0394182 0.001" pos="0.386374 -0.68663 0.618097" quat="0.878289 -0.224498 0.343739 -0.245055" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0474798 0.0210217 0.001" pos="-0.246034 -0.783847 0.580736" quat="0.0939206 -0.268675 0.0440016 0.957631" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0667018 0.0202361 0.001" pos="0.324961 -0.576384 0.637868" quat="0.864588 -0.436613 0.195354 0.153927" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117124 0.05 0.001" pos="-0.130145 -0.495389 0.686359" quat="0.371645 0.055299 -0.286922 -0.881191" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102348 0.0321196 0.001" pos="-0.293714 -0.577062 0.744166" quat="0.0854651 -0.127605 -0.415462 0.896551" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.122499 0.0457617 0.001" pos="0.0278541 -0.44865 0.748735" quat="0.0543587 -0.360193 0.609713 -0.703958" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0979915 0.0321779 0.001" pos="0.319324 -0.340249 0.695655" quat="0.774635 -0.190857 -0.0237402 0.602454" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0826207 0.0270099 0.001" pos="0.388906 -0.372145 0.637676" quat="0.866173 0.167374 0.411252 0.229351" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0442572 0.0166113 0.001" pos="0.291299 -0.607782 0.720317" quat="-0.000870318 0.611808 0.124711 0.781113" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0909394 0.0328577 0.001" pos="0.253586 -0.529352 0.695272" quat="0.783484 0.0792573 -0.283308 0.547364" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0767025 0.029092 0.001" pos="0.238669 -0.780983 0.731023" quat="0.931457 0.0687371 -0.229104 0.274179" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0455855 0.015 0.001" pos="0.262541 -0.697364 0.674429" quat="0.752475 -0.0548775 -0.240765 -0.610575" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0752588 0.0270824 0.001" pos="-0.108981 -0.268735 0.502155" quat="0.28446 -0.197799 0.190007 0.918616" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0991282 0.0418942 0.001" pos="0.365622 -0.830504 0.642241" quat="0.970416 0.0672798 0.19291 0.128652" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0477525 0.0186622 0.001" pos="0.329747 -0.561807 0.713847" quat="0.781013 0.129303 -0.220808 0.569688" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0762398 0.0275718 0.001" pos="0.0190096 -0.631117 0.792169" quat="0.712474 -0.535776 -0.0714173 -0.447465" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0982757 0.0335223 0.001" pos="0.250399 -0.297481 0.604398" quat="0.941588 -0.0861406 0.317948 0.0700108" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0552418 0.0223667 0.001" pos="0.149139 -0.328503 0.741908" quat="0.972659 -0.207384 -0.0969685 -0.0390213" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0548628 0.0191987 0.001" pos="-0.372253 -0.50926 0.611667" quat="0.05327 -0.477374 -0.212702 0.850902" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123083 0.0492291 0.001" pos="0.373288 -0.788174 0.672732" quat="0.954332 -0.171376 -0.0322913 0.242564" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0930784 0.0341305 0.001" pos="-0.292566 -0.397761 0.646499" quat="0.636802 0.0342613 0.339737 0.691295" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0766481 0.0233019 0.001" pos="-0.13284 -0.265266 0.53537" quat="0.178883 -0.0400146 0.494581 0.849582" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0486818 0.0215001 0.001" pos="0.0466344 -0.566672 0.670924" quat="0.8277 0.504974 0.195924 0.146723" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0721496 0.0279379 0.001" pos="-0.234389 -0.530187 0.753207" quat="0.0101462 0.0681814 -0.171747 -0.982726" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0874935 0.032574 0.001" pos="0.367364 -0.354806 0.636467" quat="0.831717 -0.0868284 0.288404 0.466402" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.105193 0.0355979 0.001" pos="0.220686 -0.600096 0.786487" quat="0.211809 -0.588576 -0.190515 -0.756584" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0755209 0.0263419 0.001" pos="0.347226 -0.606475 0.649095" quat="0.91308 -0.340488 0.0533807 0.217952" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102263 0.0447455 0.001" pos="-0.128213 -0.804346 0.708392" quat="0.759796 0.100029 -0.561534 -0.312065" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0938494 0.0357308 0.001" pos="0.115445 -0.239068 0.735492" quat="0.499282 -0.0525845 -0.16878 0.848213" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.083104 0.0364077 0.001" pos="0.193301 -0.280809 0.771198" quat="0.913542 -0.163736 -0.10095 0.358387" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0793229 0.0274722 0.001" pos="0.28014 -0.912091 0.676268" quat="0.81442 -0.214679 0.340224 -0.418188" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0881433 0.0321209 0.001" pos="0.355377 -0.317884 0.681637" quat="0.736132 0.00216508 0.178543 0.652861" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0863913 0.0328649 0.001" pos="-0.0956831 -0.345973 0.746821" quat="0.912804 0.148342 -0.0564299 0.376297" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0723711 0.025069 0.001" pos="-0.15694 -0.507274 0.741974" quat="0.773409 0.148546 -0.465447 -0.403895" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11192 0.0498716 0.001" pos="-0.111484 -0.615204 0.787741" quat="-0.0455659 -0.273232 0.451001 -0.848449" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0430284 0.0155521 0.001" pos="0.351421 -0.671482 0.591688" quat="0.709992 0.56997 -0.0273869 -0.412668" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0783737 0.0289769 0.001" pos="-0.00672551 -0.265875 0.642705" quat="0.78498 0.334799 -0.423918 0.303331" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0502737 0.0188178 0.001" pos="0.335564 -0.613004 0.676147" quat="0.816179 -0.535518 0.00860865 0.216791" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0814909 0.0267246 0.001" pos="-0.27367 -0.458351 0.675518" quat="0.082578 0.115931 -0.130424 -0.981188" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0455859 0.0192595 0.001" pos="-0.186028 -0.850308 0.639707" quat="0.749752 -0.164099 -0.141987 -0.625127" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0447868 0.0169711 0.001" pos="-0.0295511 -0.524844 0.777642" quat="0.25506 0.259029 0.327343 0.872178" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0505428 0.0168227 0.001" pos="0.318035 -0.61694 0.689337" quat="0.915961 0.122724 -0.247411 -0.291106" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.098266 0.0319383 0.001" pos="0.4378 -0.452094 0.658244" quat="0.950254 0.199562 0.16635 -0.171816" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0834931 0.0361358 0.001" pos="0.316291 -0.860251 0.657676" quat="0.916576 -0.266 0.288327 -0.0774627" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0892443 0.0328514 0.001" pos="0.288928 -0.522314 0.64339" quat="0.699482 0.17436 0.178591 0.669648" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0441296 0.0159118 0.001" pos="-0.0769193 -0.614638 0.763427" quat="0.258047 -0.282157 0.245825 -0.890713" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0659253 0.026751 0.001" pos="-0.134495 -0.44494 0.795134" quat="0.764611 -0.209465 -0.259277 0.551607" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.110972 0.0478691 0.001" pos="0.263104 -0.283128 0.661798" quat="0.938826 0.0107639 0.263007 0.222077" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0516176 0.0203644 0.001" pos="0.184004 -0.297927 0.77872" quat="0.873104 0.114548 0.0995261 0.463318" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.104241 0.0394447 0.001" pos="0.276184 -0.794521 0.76028" quat="0.956546 0.0925684 -0.178406 0.211242" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.116074 0.0449022 0.001" pos="0.13766 -0.534381 0.735647" quat="0.983569 0.121056 0.0706911 0.113756" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0949787 0.0389329 0.001" pos="-0.229798 -0.334928 0.709618" quat="0.553988 -0.112683 -0.144181 0.812165" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0932003 0.0416325 0.001" pos="-0.0694175 -0.511346 0.773769" quat="0.397268 0.13457 -0.0130423 0.907689" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0617344 0.0189941 0.001" pos="-0.375545 -0.577999 0.685297" quat="0.434216 0.0247709 0.143909 -0.888894" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0679167 0.0240302 0.001" pos="-0.126663 -0.641781 0.807948" quat="0.782889 -0.38275 -0.0735479 -0.484951" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0866322 0.0348416 0.001" pos="-0.378646 -0.600544 0.617196" quat="0.254856 0.393889 -0.350359 -0.810647" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0549039 0.024642 0.001" pos="0.230606 -0.873246 0.695582" quat="0.740391 0.599668 -0.122577 -0.277839" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0890968 0.032059 0.001" pos="0.227552 -0.414535 0.774217" quat="0.934099 0.202441 -0.198099 -0.217331" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.121851 0.0387148 0.001" pos="-0.389991 -0.406616 0.666059" quat="0.52664 -0.0795119 -0.126909 0.836793" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.10209 0.0425157 0.001" pos="0.348239 -0.561639 0.54033" quat="0.806331 -0.252873 0.233225 0.481135" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117816 0.0389469 0.001" pos="0.324412 -0.843243 0.573897" quat="0.931022 -0.140459 0.336739 0.00874023" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.047861 0.0189628 0.001" pos="0.0585618 -0.604789 0.735101" quat="0.939123 0.326133 -0.0750821 -0.0777628" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0754437 0.0327758 0.001" pos="-0.150099 -0.595287 0.84311" quat="0.725149 0.354631 -0.501721 0.31092" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0410652 0.015 0.001" pos="-0.0479596 -0.568338 0.759215" quat="0.273873 0.0756516 -0.444645 0.849447" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0726222 0.0273653 0.001" pos="0.000162671 -0.331989 0.701592" quat="0.620255 0.563332 0.149846 0.524868" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.108929 0.0389814 0.001" pos="0.154613 -0.197846 0.626663" quat="0.661533 -0.312129 -0.0939109 0.675374" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.116371 0.0350917 0.001" pos="0.188541 -0.883302 0.827908" quat="0.421637 -0.309835 -0.438813 -0.730526" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.104727 0.0468687 0.001" pos="-0.278192 -0.547638 0.747449" quat="0.197225 0.0741178 0.337411 0.917476" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0495975 0.0161637 0.001" pos="-0.225332 -0.438917 0.734101" quat="0.173175 -0.125685 0.0978808 -0.971922" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0887602 0.0286619 0.001" pos="-0.236543 -0.575665 0.757918" quat="0.230794 -0.0246349 0.0392181 -0.9719" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0821071 0.0272844 0.001" pos="0.201246 -0.933612 0.698254" quat="0.777211 0.150482 0.0459985 -0.609248" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.119317 0.0395568 0.001" pos="-0.0723084 -0.505576 0.740159" quat="0.88193 -0.120586 -0.323953 -0.320488" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0857769 0.0281336 0.001" pos="0.369378 -0.600712 0.678005" quat="0.964041 -0.180866 0.138331 -0.137028" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0456167 0.0170111 0.001" pos="-0.213069 -0.507242 0.770385" quat="0.127708 -0.090608 0.0543575 0.986167" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0719388 0.0228601 0.001" pos="0.286044 -0.543103 0.63243" quat="0.732123 -0.0911442 -0.0287967 0.674433" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0911794 0.0281426 0.001" pos="0.28233 -0.859354 0.732773" quat="0.996077 -0.0486876 -0.0252814 -0.0694335" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.05937 0.0234318 0.001" pos="0.346261 -0.668327 0.671164" quat="0.818698 -0.289471 -0.324394 -0.375111" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109262 0.038824 0.001" pos="0.291173 -0.70142 0.734641" quat="0.746253 -0.156052 -0.450616 -0.464435" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0884324 0.036616 0.001" pos="-0.271473 -0.556078 0.781266" quat="0.251368 0.123518 0.162854 0.946064" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0492159 0.0171299 0.001" pos="-0.253375 -0.782072 0.587516" quat="0.0882639 -0.227702 -0.114598 0.962927" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0634004 0.0218328 0.001" pos="0.28443 -0.511321 0.627535" quat="0.659406 -0.405778 -0.047689 0.631073" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.123631 0.0455448 0.001" pos="-0.260233 -0.541656 0.65986" quat="0.36427 -0.0943443 0.212954 -0.901697" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0909208 0.031672 0.001" pos="-0.390833 -0.561037 0.629835" quat="0.1843 0.326611 -0.053431 -0.925475" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.124388 0.0430615 0.001" pos="-0.198042 -0.88787 0.516215" quat="0.293325 0.606655 -0.267744 -0.688654" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.107552 0.0327559 0.001" pos="0.0509564 -0.422803 0.837152" quat="0.4415 -0.130855 -0.331957 -0.823261" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.041029 0.015 0.001" pos="0.292295 -0.647293 0.700663" quat="0.608476 -0.385675 -0.378612 -0.581089" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.102557 0.0337892 0.001" pos="0.273737 -0.526997 0.732309" quat="0.323203 0.507432 0.274444 0.750156" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.07997 0.0350631 0.001" pos="0.290875 -0.863681 0.59533" quat="0.908053 -0.0848689 0.392981 -0.117481" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0962775 0.0325844 0.001" pos="-0.208694 -0.632308 0.669872" quat="0.395869 0.0314232 0.387993 -0.831722" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0580861 0.0257626 0.001" pos="0.0687783 -0.319625 0.718251" quat="0.325961 0.0441154 0.191484 0.924736" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0854603 0.0371303 0.001" pos="0.232592 -0.415057 0.811939" quat="0.267474 0.289917 -0.388265 0.83286" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.103949 0.0407158 0.001" pos="-0.314786 -0.592011 0.76956" quat="0.435744 -0.419253 -0.149371 -0.782331" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.105321 0.034944 0.001" pos="0.21276 -0.227542 0.598599" quat="0.827582 -0.172156 0.28216 0.453714" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0472846 0.0165302 0.001" pos="-0.162632 -0.54407 0.815324" quat="0.724038 0.179916 -0.395879 0.535425" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0886451 0.0391159 0.001" pos="0.316218 -0.707027 0.69404" quat="0.822827 0.0412299 -0.195779 -0.531909" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.12151 0.05 0.001" pos="0.244266 -0.910866 0.804814" quat="0.654257 -0.14357 -0.606639 -0.428164" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0869253 0.0286434 0.001" pos="0.380025 -0.695824 0.568842" quat="0.890305 -0.18955 0.319611 -0.263204" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.046395 0.0164949 0.001" pos="-0.368253 -0.565988 0.631138" quat="0.258718 0.387646 -0.181434 -0.865954" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0416472 0.015 0.001" pos="-0.179351 -0.793489 0.68213" quat="0.667908 0.378125 -0.617265 -0.172929" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0614413 0.0254798 0.001" pos="-0.00730973 -0.48833 0.758504" quat="0.570119 -0.180943 -0.220356 0.770498" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.123348 0.04743 0.001" pos="-0.13095 -0.481882 0.725847" quat="0.387692 -0.0354523 0.0260365 0.920739" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.104603 0.0341761 0.001" pos="0.0671456 -0.433958 0.66531" quat="0.948188 -0.107526 -0.169676 -0.246145" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0871746 0.0379015 0.001" pos="0.211675 -0.364749 0.814276" quat="0.955626 -0.159108 -0.212587 -0.127552" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0985394 0.0440182 0.001" pos="-0.0679163 -0.487052 0.6871" quat="0.570256 0.0418511 0.150847 0.806413" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0410878 0.015 0.001" pos="0.192316 -0.323457 0.676377" quat="0.686612 -0.605098 0.0257244 0.402192" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0734876 0.0317974 0.001" pos="0.144092 -0.267926 0.770113" quat="0.686523 0.141389 0.160516 0.694932" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0893217 0.0361896 0.001" pos="-0.203167 -0.85564 0.624438" quat="0.61808 0.226527 -0.130079 -0.741446" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0538793 0.020581 0.001" pos="0.0608908 -0.271329 0.687275" quat="0.594412 0.162249 0.24416 0.748823" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.104498 0.0432824 0.001" pos="0.214069 -0.75145 0.779378" quat="0.600937 0.558811 -0.0155698 0.571281" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.121407 0.05 0.001" pos="0.263999 -0.752012 0.756929" quat="0.655895 -0.198073 -0.19467 -0.701906" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0888604 0.0383554 0.001" pos="0.0886717 -0.226588 0.70755" quat="0.735669 0.0528368 0.105031 0.667059" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0660434 0.0227025 0.001" pos="-0.157978 -0.800686 0.667458" quat="0.311536 -0.598279 0.0758069 -0.734344" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0720895 0.0319653 0.001" pos="-0.281124 -0.483506 0.59038" quat="0.437705 -0.236864 0.269889 0.824299" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0797289 0.024286 0.001" pos="0.331071 -0.551751 0.695062" quat="0.821253 -0.275232 -0.091569 0.49133" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0675143 0.02532 0.001" pos="0.0391854 -0.383936 0.711929" quat="0.975717 0.0303309 -0.157973 0.148664" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.109662 0.0338087 0.001" pos="-0.33897 -0.487954 0.557575" quat="0.426772 -0.227764 0.520702 0.703462" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0859902 0.0364242 0.001" pos="-0.156126 -0.676971 0.694493" quat="0.637669 0.2376 -0.0567168 -0.730553" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0427809 0.015 0.001" pos="0.0208058 -0.351124 0.670122" quat="0.940602 0.234583 0.0107656 0.245201" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.090496 0.0311032 0.001" pos="0.398886 -0.642584 0.620966" quat="0.933963 0.263673 0.164567 -0.176371" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0571289 0.0220854 0.001" pos="0.00377418 -0.62079 0.788018" quat="0.732478 -0.48741 -0.0899779 -0.466703" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0521775 0.0193625 0.001" pos="0.069253 -0.378832 0.792064" quat="0.315796 -0.068428 -0.470314 -0.821216" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.059313 0.0265961 0.001" pos="0.16391 -0.309578 0.63561" quat="0.884831 0.224104 0.249304 0.323571" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.123287 -0.315554 0.3" quat="0.960934 0 0 -0.276777" material="board"/>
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
    <body name="avocado" pos="-0.0132866 -0.355554 0.550043" quat="0.996287 0.0850074 0.0136502 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189015 0.0189015 0.0253378" pos="0 0 -0.00161617" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.017446 0.017446 0.0248286" pos="0 0 0.00212537" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0249539 0.00120099 -0.000949119 0.053006" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00120099 -0.000949119 0.053006 0.00480398 -0.00379647 0.081058" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00480398 -0.00379647 0.081058 0.010809 -0.00854207 0.10911" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0368401 -0.0374694 0.581714" xyaxes="-0.99892 -0.0464698 0 0.00670149 -0.144056 0.989547" fovy="69.4"/>
  </worldbody>
</mujoco>
