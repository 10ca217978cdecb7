<mujoco model="hard-v2-267">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.317614" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.317614 -0.0467082 -0.454818 0.536104" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0467082 -0.454818 0.536104 -0.0730922 -0.472858 0.680874" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0730922 -0.472858 0.680874 -0.124843 -0.513395 0.779484" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0730922 -0.472858 0.680874 -0.121387 -0.450768 0.763121" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0730922 -0.472858 0.680874 -0.0685766 -0.48956 0.770966" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0467082 -0.454818 0.536104 -0.153407 -0.402499 0.610481" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.153407 -0.402499 0.610481 -0.198475 -0.391514 0.684171" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.153407 -0.402499 0.610481 -0.240919 -0.336462 0.629697" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.317614 -0.0610314 -0.582144 0.567604" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0610314 -0.582144 0.567604 -0.18344 -0.655229 0.661643" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.18344 -0.655229 0.661643 -0.214021 -0.73051 0.738571" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.18344 -0.655229 0.661643 -0.243663 -0.683182 0.753688" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0610314 -0.582144 0.567604 -0.128861 -0.586127 0.728372" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.128861 -0.586127 0.728372 -0.18153 -0.640582 0.833983" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.128861 -0.586127 0.728372 -0.19867 -0.554618 0.824932" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.317614 0.0632043 -0.590124 0.551419" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0632043 -0.590124 0.551419 0.0213457 -0.72277 0.685579" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0213457 -0.72277 0.685579 -0.0165933 -0.769513 0.774226" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0213457 -0.72277 0.685579 -0.00121245 -0.766276 0.784941" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0632043 -0.590124 0.551419 0.12291 -0.579632 0.746248" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.12291 -0.579632 0.746248 0.21175 -0.630359 0.845069" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.12291 -0.579632 0.746248 0.112384 -0.633018 0.873952" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.317614 0.059223 -0.444103 0.485792" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.059223 -0.444103 0.485792 0.136015 -0.432026 0.608826" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.136015 -0.432026 0.608826 0.216629 -0.434505 0.68065" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.136015 -0.432026 0.608826 0.223458 -0.381904 0.664573" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.059223 -0.444103 0.485792 0.109361 -0.436238 0.593299" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.109361 -0.436238 0.593299 0.166394 -0.417193 0.648208" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.109361 -0.436238 0.593299 0.186683 -0.418031 0.643778" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.109361 -0.436238 0.593299 0.152918 -0.387945 0.655156" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.059223 -0.444103 0.485792 0.0383287 -0.348856 0.569916" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0383287 -0.348856 0.569916 0.0673317 -0.273467 0.606791" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0383287 -0.348856 0.569916 0.0611582 -0.293031 0.628485" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="-0.0730922 -0.472858 0.680874 -0.0130423 -0.319262 0.65575" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0943383 0.0290552 0.001" pos="0.2852 -0.459058 0.689994" quat="0.859096 -0.343841 -0.0392579 -0.377077" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0644152 0.0248756 0.001" pos="-0.0283025 -0.428215 0.801325" quat="0.858439 0.129029 -0.151607 0.472703" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.119285 0.0402708 0.001" pos="0.279223 -0.315702 0.681245" quat="0.829871 0.210659 0.124612 0.501407" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0785757 0.0297369 0.001" pos="0.256557 -0.701317 0.804429" quat="0.851948 -0.132805 0.311833 -0.399134" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0726558 0.0279714 0.001" pos="0.0989768 -0.344449 0.708822" quat="0.374015 0.229129 -0.299743 0.847211" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.117221 0.045091 0.001" pos="-0.0924446 -0.61902 0.778129" quat="0.62332 -0.146719 0.124934 -0.75785" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0818649 0.0283157 0.001" pos="-0.157531 -0.706514 0.802566" quat="0.796197 -0.342702 -0.468578 -0.170468" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0881333 0.0374997 0.001" pos="0.00280125 -0.706844 0.850343" quat="0.579678 0.493882 -0.157773 0.628619" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0442592 0.015 0.001" pos="-0.140018 -0.566839 0.762158" quat="0.570484 0.169341 -0.0415085 -0.802589" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0462376 0.020404 0.001" pos="-0.272931 -0.713812 0.710678" quat="0.282456 0.249607 -0.199644 -0.904465" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0677804 0.0284881 0.001" pos="-0.228296 -0.762027 0.758639" quat="0.744599 0.090991 -0.179745 -0.636384" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.116431 0.0396334 0.001" pos="0.27055 -0.714369 0.770009" quat="0.877222 0.0805642 0.220723 -0.418655" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.080261 0.0291157 0.001" pos="-0.293628 -0.732714 0.694409" quat="0.117621 0.129272 -0.194213 -0.965264" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0453777 0.015 0.001" pos="-0.227223 -0.685203 0.767299" quat="0.237617 0.510547 -0.00435445 0.826354" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0691937 0.0292305 0.001" pos="0.0528855 -0.80173 0.798143" quat="0.933557 -0.0586892 -0.229439 -0.269046" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0639564 0.0196968 0.001" pos="-0.306333 -0.356476 0.59027" quat="0.108119 0.272154 -0.0874304 -0.952155" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0624475 0.0277041 0.001" pos="0.201627 -0.351152 0.617122" quat="0.815805 0.120084 0.220809 0.520851" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.105258 0.0412543 0.001" pos="-0.235303 -0.496797 0.745194" quat="0.0632945 -0.067917 0.251987 0.963267" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0822476 0.0294658 0.001" pos="0.0639846 -0.837293 0.797711" quat="0.909259 0.0919726 -0.111687 -0.390275" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0912995 0.0320633 0.001" pos="0.0853317 -0.229636 0.517955" quat="0.789494 -0.0712965 0.418875 0.4429" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0800298 0.0260963 0.001" pos="0.286125 -0.411556 0.607396" quat="0.943012 -0.197651 0.262912 -0.0503962" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.12282 0.05 0.001" pos="0.180952 -0.263262 0.646074" quat="0.665217 0.149554 0.147823 0.716427" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0583737 0.0188236 0.001" pos="-0.231094 -0.609805 0.785869" quat="0.307635 0.0193326 -0.0219355 -0.951055" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.120807 0.0443276 0.001" pos="-0.252825 -0.540309 0.742881" quat="0.0911882 0.143155 -0.0658206 -0.98329" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0468626 0.015 0.001" pos="0.0921376 -0.579966 0.89036" quat="0.48964 0.287882 -0.133807 0.812079" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0754587 0.0264175 0.001" pos="-0.183998 -0.511643 0.756279" quat="0.319572 -0.117901 0.250693 -0.90616" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0792361 0.0316578 0.001" pos="-0.136902 -0.537478 0.886876" quat="0.843074 0.253639 -0.399122 0.256116" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0428456 0.0157059 0.001" pos="0.0156511 -0.260825 0.637977" quat="0.326414 0.0994631 -0.0421523 0.939033" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0510652 0.0204757 0.001" pos="-0.0852305 -0.490029 0.821792" quat="0.80801 0.318778 -0.37561 0.323136" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117213 0.0462744 0.001" pos="-0.273507 -0.573865 0.821803" quat="0.617476 0.0765674 -0.329094 0.710322" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.117439 0.0450676 0.001" pos="0.00226518 -0.706479 0.869788" quat="0.273133 0.0983055 -0.2726 -0.917291" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0529817 0.0211213 0.001" pos="-0.117593 -0.579884 0.774131" quat="0.735547 -0.0303994 0.0519848 -0.674791" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0978194 0.0386625 0.001" pos="0.20607 -0.733545 0.813795" quat="0.687785 0.256718 -0.149413 -0.662362" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.117601 0.0365515 0.001" pos="0.274081 -0.541417 0.764324" quat="0.96025 0.154808 0.105961 0.206702" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0790177 0.0329177 0.001" pos="-0.276571 -0.391654 0.637341" quat="0.0870231 -0.121638 0.493999 0.856502" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0907737 0.0363795 0.001" pos="0.139805 -0.394635 0.719402" quat="0.605393 0.30112 -0.527349 0.514518" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0597211 0.0258372 0.001" pos="0.052654 -0.753851 0.789295" quat="0.820539 -0.428863 -0.320961 -0.19944" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.122694 0.043498 0.001" pos="0.105518 -0.763504 0.81762" quat="0.931632 -0.0445659 -0.349129 -0.0904701" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112654 0.05 0.001" pos="0.0768575 -0.183702 0.51653" quat="0.727417 -0.0904209 0.419452 0.535489" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0523414 0.0200597 0.001" pos="-0.149068 -0.366937 0.715504" quat="0.834309 0.313564 -0.289747 0.348788" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113864 0.0433335 0.001" pos="0.146484 -0.716841 0.903231" quat="0.534634 -0.0782111 -0.40849 -0.735653" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0907357 0.0355895 0.001" pos="0.197363 -0.299455 0.721279" quat="0.62041 0.10286 -0.335326 0.701476" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0411041 0.0157562 0.001" pos="-0.158159 -0.474597 0.752538" quat="0.231476 0.0726586 0.151039 0.958294" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.119617 0.05 0.001" pos="-0.260182 -0.678376 0.85378" quat="0.4616 0.339817 -0.400925 0.71464" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.122044 0.05 0.001" pos="-0.148261 -0.739385 0.771159" quat="0.0979227 -0.0147354 -0.264096 0.9594" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.080413 0.0309224 0.001" pos="0.161851 -0.325001 0.654945" quat="0.686642 0.200717 0.100824 0.691426" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.118791 0.0365634 0.001" pos="0.150295 -0.22012 0.520342" quat="0.902954 -0.0718957 0.321072 0.276437" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0663399 0.021259 0.001" pos="-0.197173 -0.697066 0.779734" quat="0.487124 0.28189 -0.144842 -0.813799" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0698685 0.0313587 0.001" pos="-0.283884 -0.343022 0.561907" quat="0.0019733 -0.425552 -0.0216042 0.904674" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0500343 0.0164729 0.001" pos="0.188845 -0.423508 0.571227" quat="0.929131 -0.138953 0.32875 0.0965964" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0754475 0.0253209 0.001" pos="0.127282 -0.363908 0.702101" quat="0.539558 0.229896 -0.347911 0.731425" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0823977 0.0357908 0.001" pos="-0.00135637 -0.259192 0.654385" quat="0.390599 0.246822 -0.317415 0.828106" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0864761 0.0364169 0.001" pos="-0.0729477 -0.580741 0.721827" quat="0.693437 -0.105379 0.0686201 -0.709458" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.118546 0.0442467 0.001" pos="-0.0401272 -0.608434 0.746407" quat="0.835683 -0.0447203 -0.0892574 -0.540063" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.089335 0.0375284 0.001" pos="-0.179893 -0.741066 0.805609" quat="0.857409 -0.19172 -0.260809 -0.40009" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106836 0.0400914 0.001" pos="-0.248308 -0.774853 0.629765" quat="0.486594 0.211828 0.153385 -0.833563" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0733559 0.0323895 0.001" pos="-0.195249 -0.752911 0.745715" quat="0.755929 -0.273285 0.0161591 -0.594665" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0536556 0.0217782 0.001" pos="-0.17212 -0.602215 0.85786" quat="0.557099 -0.520708 -0.11279 -0.637011" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.112497 0.0467075 0.001" pos="-0.128476 -0.619228 0.714804" quat="0.63006 0.0643471 0.0678958 -0.770891" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0914637 0.0342299 0.001" pos="-0.270074 -0.583755 0.729298" quat="0.44311 0.15045 0.0170328 0.883588" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0678475 0.0286733 0.001" pos="0.275562 -0.585831 0.828051" quat="0.965638 -0.064861 0.0302025 0.249848" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0547157 0.0197044 0.001" pos="-0.26449 -0.559406 0.802459" quat="0.060731 0.155717 0.158963 -0.973034" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0625108 0.0274865 0.001" pos="-0.164241 -0.789881 0.736356" quat="0.905461 -0.0354778 0.0323059 -0.421707" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.116439 0.0434748 0.001" pos="-0.268689 -0.307504 0.619067" quat="0.388054 0.0215686 0.340891 0.856004" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0547476 0.0214375 0.001" pos="-0.162457 -0.442515 0.703024" quat="0.140628 -0.154798 0.027588 0.977497" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0659334 0.0219842 0.001" pos="-0.0807975 -0.576748 0.79302" quat="0.703247 0.498359 -0.409689 -0.298725" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0850313 0.0282464 0.001" pos="-0.0742459 -0.590578 0.742255" quat="0.787843 0.108218 -0.136383 -0.590755" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0658304 0.024098 0.001" pos="0.180357 -0.409102 0.739277" quat="0.427747 0.452205 -0.330972 0.709225" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.103786 0.0392232 0.001" pos="-0.247934 -0.655255 0.845545" quat="0.460071 -0.182678 0.0132713 -0.868785" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.112267 0.0341613 0.001" pos="-0.022463 -0.211875 0.658952" quat="0.28156 0.296289 0.132743 0.902948" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.074771 0.0314289 0.001" pos="-0.132225 -0.613737 0.844484" quat="0.601578 -0.531321 -0.205973 -0.559801" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0797127 0.0318559 0.001" pos="-0.143348 -0.60637 0.913621" quat="0.648952 0.529555 -0.252557 0.484404" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0449771 0.0179907 0.001" pos="-0.207813 -0.695399 0.800194" quat="0.845328 -0.290318 -0.373232 -0.248665" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0847185 0.0257344 0.001" pos="-0.24368 -0.811097 0.687877" quat="0.578368 0.129532 0.269504 -0.758999" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.112314 0.0461437 0.001" pos="0.242831 -0.743383 0.801047" quat="0.481038 0.640547 -0.341043 -0.491927" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0590688 0.0246475 0.001" pos="-0.129712 -0.458241 0.797199" quat="0.17697 0.238153 0.179408 0.937965" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.121619 0.0393564 0.001" pos="-0.0155396 -0.302588 0.737254" quat="0.0511469 -0.474128 -0.0626538 -0.876733" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0981839 0.0425334 0.001" pos="-0.163951 -0.543502 0.764881" quat="0.276602 0.0915287 -0.597944 -0.746711" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0472142 0.0190223 0.001" pos="-0.115265 -0.528434 0.773696" quat="0.353364 0.0541299 -0.364307 -0.859933" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.107118 0.0416302 0.001" pos="-0.320055 -0.727959 0.6745" quat="0.2036 0.225591 -0.160329 -0.939122" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0984387 0.0369984 0.001" pos="-0.247446 -0.48073 0.637247" quat="0.369433 -0.13545 0.305379 -0.867131" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0693624 0.0211006 0.001" pos="-0.317558 -0.370454 0.634739" quat="0.205007 0.0148354 -0.218557 -0.953931" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.121679 0.05 0.001" pos="-0.00580739 -0.659064 0.863291" quat="0.673871 -0.136102 -0.582089 0.434218" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0461785 0.015 0.001" pos="0.169386 -0.63206 0.892886" quat="0.979748 -0.056409 -0.191333 -0.0174032" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.115744 0.0447541 0.001" pos="-0.0913334 -0.622099 0.719014" quat="0.719612 0.066743 -0.0229993 -0.690779" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0923928 0.0356883 0.001" pos="-0.107853 -0.444207 0.858388" quat="0.688569 0.313782 -0.282965 0.589359" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103084 0.0431122 0.001" pos="-0.125689 -0.804172 0.745691" quat="0.137918 0.135587 -0.0950055 -0.976508" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0625707 0.0263763 0.001" pos="-0.226238 -0.697692 0.80647" quat="0.459958 0.0162533 0.356834 -0.812923" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.121089 0.0499397 0.001" pos="-0.154148 -0.347693 0.683492" quat="0.514117 0.0421998 0.259966 0.816285" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.12011 0.0409489 0.001" pos="0.281064 -0.688545 0.751858" quat="0.847249 -0.355108 0.360282 -0.162063" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.116501 0.0433886 0.001" pos="0.0363216 -0.887158 0.767837" quat="0.815695 -0.151673 0.0953 -0.550049" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0540393 0.0176777 0.001" pos="0.270928 -0.42466 0.690744" quat="0.772735 -0.496664 0.00868167 -0.395133" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0880121 0.0362608 0.001" pos="0.194585 -0.339672 0.681422" quat="0.6929 0.342 0.0447145 0.633188" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0468515 0.0172428 0.001" pos="0.210152 -0.589224 0.88554" quat="0.711587 0.215398 -0.40025 0.535769" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0549251 0.0178585 0.001" pos="0.195819 -0.690058 0.819947" quat="0.69789 0.15486 -0.0954672 -0.692715" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0535996 0.0200967 0.001" pos="0.171327 -0.65889 0.853191" quat="0.94007 -0.168897 -0.00992193 -0.296048" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0674024 0.022803 0.001" pos="0.140817 -0.302626 0.647262" quat="0.986253 -0.103231 -0.108162 -0.0703489" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.107781 0.035332 0.001" pos="-0.295577 -0.608462 0.783654" quat="0.207238 0.0646586 0.120183 -0.968725" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0708908 0.0234023 0.001" pos="-0.257133 -0.553769 0.76448" quat="0.0899207 -0.177513 0.156907 0.967359" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.108034 0.0327696 0.001" pos="-0.329772 -0.691066 0.669408" quat="0.101914 0.165102 0.092744 -0.976603" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0780815 0.0308803 0.001" pos="0.115298 -0.243388 0.576265" quat="0.832416 0.34521 0.367071 0.230591" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0844794 0.0366709 0.001" pos="-0.293602 -0.625044 0.678252" quat="0.214433 0.0116608 0.371219 0.903371" material="leaf"/>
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
    <body name="avocado" pos="0.0184496 -0.335141 0.547873" quat="0.996018 -0.0516253 -0.0726806 0">
      <geom name="avocado_body" type="ellipsoid" size="0.02222 0.02222 0.0284935" pos="0 0 -0.00873921" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0155221 0.0155221 0.0257401" pos="0 0 0.0114927" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0352327 -0.00171347 0.000496041 0.0609403" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00171347 0.000496041 0.0609403 -0.0068539 0.00198417 0.0866478" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0068539 0.00198417 0.0866478 -0.0154213 0.00446437 0.112355" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0601484 -0.0487218 0.582305" xyaxes="-0.992092 0.125513 0 -0.0102231 -0.0808062 0.996677" fovy="69.4"/>
  </worldbody>
</mujoco>
