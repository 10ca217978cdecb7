<mujoco model="hard-v2-022">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.318474" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.318474 -0.089803 -0.508279 0.473688" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.089803 -0.508279 0.473688 -0.160922 -0.433149 0.547691" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.160922 -0.433149 0.547691 -0.226037 -0.383624 0.562227" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.160922 -0.433149 0.547691 -0.184495 -0.401971 0.624452" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.089803 -0.508279 0.473688 -0.206686 -0.480896 0.533394" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.206686 -0.480896 0.533394 -0.281057 -0.445733 0.52999" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.206686 -0.480896 0.533394 -0.258379 -0.462319 0.606684" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.206686 -0.480896 0.533394 -0.30117 -0.477429 0.535483" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.318474 -0.00765214 -0.611455 0.473742" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.00765214 -0.611455 0.473742 -0.085617 -0.587234 0.58011" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.085617 -0.587234 0.58011 -0.155977 -0.592375 0.64403" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.085617 -0.587234 0.58011 -0.156304 -0.608746 0.644679" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.00765214 -0.611455 0.473742 0.0497452 -0.710138 0.55295" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0497452 -0.710138 0.55295 0.105725 -0.73345 0.617891" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0497452 -0.710138 0.55295 0.121208 -0.739895 0.607637" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.00765214 -0.611455 0.473742 -0.0738756 -0.600454 0.573776" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0738756 -0.600454 0.573776 -0.122307 -0.555098 0.627087" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0738756 -0.600454 0.573776 -0.106852 -0.567034 0.64599" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0738756 -0.600454 0.573776 -0.0820275 -0.598908 0.661352" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.318474 0.114778 -0.59958 0.529531" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.114778 -0.59958 0.529531 0.256662 -0.630293 0.585758" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.256662 -0.630293 0.585758 0.327941 -0.601814 0.645042" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.256662 -0.630293 0.585758 0.33672 -0.677704 0.62725" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.114778 -0.59958 0.529531 0.260833 -0.6124 0.585977" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.260833 -0.6124 0.585977 0.349556 -0.585604 0.649499" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.260833 -0.6124 0.585977 0.360436 -0.588693 0.591456" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.318474 0.0289011 -0.472793 0.471846" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0289011 -0.472793 0.471846 0.0151604 -0.39958 0.55173" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0151604 -0.39958 0.55173 0.0174366 -0.315557 0.571082" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0151604 -0.39958 0.55173 0.0326107 -0.324642 0.589776" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0151604 -0.39958 0.55173 0.0414226 -0.327452 0.580117" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0289011 -0.472793 0.471846 0.00642811 -0.45134 0.590666" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.00642811 -0.45134 0.590666 0.0219934 -0.458199 0.669118" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.00642811 -0.45134 0.590666 -0.0100643 -0.447333 0.667463" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.00642811 -0.45134 0.590666 -0.0354238 -0.391395 0.643254" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="-0.0339594 -0.393493 0.641414 -0.00822027 -0.372822 0.638336" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0896506 0.03975 0.001" pos="-0.0105974 -0.264088 0.523517" quat="0.559121 -0.030264 0.45069 0.695231" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0917419 0.0389754 0.001" pos="0.0620623 -0.374513 0.678331" quat="0.898765 -0.0448098 -0.220817 0.376103" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0635636 0.0241138 0.001" pos="0.385768 -0.597294 0.52191" quat="0.858732 0.0142115 0.509682 -0.0510032" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0994023 0.0414341 0.001" pos="-0.162947 -0.474924 0.560131" quat="0.531119 -0.131854 0.310551 0.777229" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0786153 0.0334988 0.001" pos="0.132635 -0.315799 0.570629" quat="0.758088 0.64609 0.0840254 0.0284643" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0531233 0.0196748 0.001" pos="-0.272536 -0.415159 0.586095" quat="0.0855701 -0.249807 0.347383 -0.899777" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105439 0.0370758 0.001" pos="0.127422 -0.642587 0.693908" quat="0.538089 0.548213 0.0626735 0.637177" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0661873 0.0213323 0.001" pos="0.394824 -0.644755 0.628487" quat="0.933724 -0.200161 0.162444 -0.248409" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0980073 0.0379289 0.001" pos="-0.0788653 -0.439512 0.710316" quat="0.0835941 0.237377 -0.0102878 0.967759" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.10552 0.0472025 0.001" pos="-0.33354 -0.518716 0.434802" quat="0.351499 0.394182 0.286389 -0.799406" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0888607 0.0363269 0.001" pos="-0.132645 -0.685734 0.650867" quat="0.49182 0.000223807 -0.213061 -0.844226" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0748343 0.0308256 0.001" pos="0.106399 -0.32683 0.637508" quat="0.933722 0.0307897 -0.35341 0.0481283" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.103441 0.0365259 0.001" pos="0.123067 -0.367973 0.620658" quat="0.931462 0.257986 -0.232192 0.109124" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0483531 0.020962 0.001" pos="-0.277854 -0.39831 0.528866" quat="0.190889 0.233679 0.254548 -0.918782" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118786 0.0472161 0.001" pos="0.107936 -0.841433 0.545297" quat="0.771047 -0.245228 0.293542 -0.509101" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.115844 0.0372268 0.001" pos="-0.179836 -0.665443 0.669394" quat="0.181528 -0.377437 0.513432 -0.748984" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0502459 0.0221426 0.001" pos="0.152918 -0.751438 0.555163" quat="0.920405 -0.152322 0.346956 -0.0963038" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104254 0.0444212 0.001" pos="0.425522 -0.656366 0.555605" quat="0.897582 -0.317778 0.255548 0.167508" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.116237 0.0490513 0.001" pos="-0.0179514 -0.705958 0.702068" quat="0.849684 -0.148863 -0.0955378 -0.496739" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0895152 0.0384834 0.001" pos="0.403555 -0.56926 0.498254" quat="0.818737 0.189602 0.541829 -0.011929" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0887536 0.029387 0.001" pos="0.0684607 -0.550627 0.677033" quat="0.80833 -0.265584 0.120821 -0.511342" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.08935 0.0273777 0.001" pos="0.36725 -0.540126 0.577138" quat="0.860774 -0.192455 0.195546 0.428708" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0555291 0.0196702 0.001" pos="-0.16726 -0.677659 0.641799" quat="0.603319 -0.217217 0.274897 -0.716418" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.123985 0.0386539 0.001" pos="0.35039 -0.701803 0.763446" quat="0.690939 -0.267922 -0.574144 -0.34811" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103838 0.0426051 0.001" pos="0.427729 -0.674846 0.563896" quat="0.912694 0.0824775 0.0883534 -0.39036" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0463141 0.0169348 0.001" pos="0.398684 -0.624332 0.559419" quat="0.889673 0.142771 0.235163 -0.364413" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.105875 0.0344439 0.001" pos="-0.217088 -0.614912 0.658898" quat="0.174376 -0.116627 0.313278 -0.926201" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.064724 0.0270715 0.001" pos="-0.133773 -0.662381 0.697826" quat="0.57613 -0.54671 -0.0188755 -0.607311" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121378 0.0491401 0.001" pos="0.406416 -0.489789 0.578004" quat="0.853403 -0.156769 0.185142 0.461356" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.096798 0.0314839 0.001" pos="0.0575913 -0.363743 0.677392" quat="0.843138 0.253709 -0.0621832 0.469983" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0976388 0.0367496 0.001" pos="0.400802 -0.488094 0.622083" quat="0.795695 0.214593 -0.0181833 0.566117" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0692611 0.0256938 0.001" pos="0.390148 -0.64259 0.612637" quat="0.957109 -0.0929337 0.173282 -0.212787" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0472591 0.0188408 0.001" pos="-0.336961 -0.434105 0.562282" quat="0.459002 -0.0433408 -0.53568 0.70745" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.108152 0.0426437 0.001" pos="0.280786 -0.752938 0.680417" quat="0.404314 -0.513109 0.196754 -0.73112" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.084311 0.0255595 0.001" pos="0.422796 -0.638938 0.596417" quat="0.930424 -0.260155 0.100345 0.237828" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0676489 0.0252217 0.001" pos="0.181751 -0.723569 0.587018" quat="0.936222 0.288835 0.200145 0.00210504" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0939445 0.0307544 0.001" pos="0.164788 -0.820362 0.552404" quat="0.83549 0.166181 0.182237 -0.49105" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0406873 0.0167021 0.001" pos="-0.170138 -0.348184 0.623072" quat="0.792539 0.0281603 0.03723 0.608032" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0537508 0.0230338 0.001" pos="0.386251 -0.638819 0.641158" quat="0.916909 -0.0430454 0.0256336 -0.39594" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.105041 0.0432087 0.001" pos="-0.28072 -0.340522 0.593467" quat="0.299634 -0.00157669 0.323677 0.897469" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.119335 0.0363144 0.001" pos="0.433026 -0.631324 0.486769" quat="0.866648 0.138209 0.409976 -0.248473" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0873368 0.0379622 0.001" pos="-0.18173 -0.589855 0.663912" quat="0.0581687 0.0627061 -0.185849 0.978849" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.10535 0.0325457 0.001" pos="0.446162 -0.654408 0.643016" quat="0.899335 0.227643 -0.296036 -0.227458" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.117093 0.043885 0.001" pos="0.125759 -0.271927 0.494954" quat="0.798965 -0.425307 0.205271 0.372333" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0794689 0.0246992 0.001" pos="0.118394 -0.331147 0.579027" quat="0.84553 0.522158 0.0440515 0.102419" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0411286 0.0156443 0.001" pos="-0.165023 -0.657466 0.624506" quat="0.568956 -0.0988512 0.304794 -0.757375" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0658308 0.0207086 0.001" pos="0.145151 -0.76194 0.555679" quat="0.93523 0.0708032 0.222921 -0.265778" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0598392 0.0206057 0.001" pos="-0.0526464 -0.47472 0.650325" quat="0.102027 -0.239296 0.178861 -0.948861" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.119081 0.05 0.001" pos="-0.32139 -0.347445 0.5782" quat="0.514786 -0.00459931 0.198885 0.833918" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0598655 0.0204506 0.001" pos="0.13376 -0.81274 0.595767" quat="0.635668 0.423975 -0.266989 -0.587272" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0913354 0.0288876 0.001" pos="0.381351 -0.531648 0.510605" quat="0.718621 -0.386414 0.241368 0.525366" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0639078 0.0214432 0.001" pos="-0.325112 -0.538369 0.503792" quat="0.45679 0.194144 0.0668021 -0.865557" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0565916 0.0251079 0.001" pos="0.388314 -0.568064 0.528824" quat="0.755652 -0.351692 0.402864 0.378157" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105515 0.0371447 0.001" pos="-0.162544 -0.705874 0.658008" quat="0.635681 -0.0191444 -0.166139 -0.753618" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.072047 0.0259125 0.001" pos="0.0466378 -0.327865 0.632552" quat="0.693212 0.441387 -0.291094 0.489795" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.116861 0.0459857 0.001" pos="-0.173716 -0.486409 0.644083" quat="0.500197 -0.108545 -0.46617 0.7216" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0826752 0.0264685 0.001" pos="0.39606 -0.663283 0.557593" quat="0.902161 0.276341 0.322931 -0.073869" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0902989 0.0292255 0.001" pos="-0.046476 -0.50354 0.680034" quat="0.806482 0.120399 -0.0763203 0.573816" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0693273 0.0233643 0.001" pos="0.375309 -0.65338 0.606537" quat="0.950553 -0.112862 0.150987 -0.246808" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0522473 0.0225708 0.001" pos="-0.0769452 -0.45401 0.669597" quat="0.0464355 -0.0238273 0.163842 -0.985105" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0421754 0.015 0.001" pos="-0.137336 -0.594072 0.658404" quat="0.0396884 0.0750197 0.0606558 0.994544" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0559802 0.0211274 0.001" pos="0.380625 -0.642914 0.672591" quat="0.858949 -0.0894729 -0.162104 -0.477413" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0843634 0.0354943 0.001" pos="0.296858 -0.615388 0.7296" quat="0.00254524 -0.651721 0.0520983 -0.756663" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0646438 0.0209291 0.001" pos="-0.252145 -0.38435 0.62169" quat="0.698648 0.225892 0.0830107 0.673775" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121213 0.05 0.001" pos="-0.2395 -0.551365 0.56404" quat="-0.0430285 -0.207957 -0.364763 0.906559" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0572257 0.0177746 0.001" pos="-0.156799 -0.679434 0.659493" quat="0.684068 0.169181 -0.308002 -0.639189" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0435295 0.0155024 0.001" pos="0.344239 -0.589947 0.589628" quat="0.774412 -0.511413 0.146735 0.342362" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0433098 0.0176315 0.001" pos="0.112111 -0.717509 0.654593" quat="0.57405 0.433937 -0.400247 0.567422" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.103793 0.0315798 0.001" pos="0.0900425 -0.325989 0.63508" quat="0.890397 0.140383 -0.323093 0.288266" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.107915 0.0461643 0.001" pos="0.162712 -0.309516 0.571443" quat="0.987053 0.138252 0.0452133 0.0675879" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.105092 0.0464991 0.001" pos="0.0836918 -0.557319 0.659155" quat="0.876889 0.0471991 -0.0603244 -0.474552" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0873006 0.033679 0.001" pos="-0.235499 -0.556998 0.611352" quat="0.294747 -0.0094852 0.444958 0.845604" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0934816 0.0323579 0.001" pos="0.0796127 -0.40806 0.714195" quat="0.877525 0.37852 -0.131931 0.263184" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.113511 0.0482605 0.001" pos="-0.172683 -0.463543 0.55467" quat="0.535725 -0.0760532 0.397696 0.740981" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0629617 0.0235031 0.001" pos="0.39418 -0.649078 0.584132" quat="0.897456 -0.209146 0.129525 -0.366133" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.120116 0.05 0.001" pos="-0.323542 -0.573532 0.598862" quat="0.417275 -0.129189 0.114383 -0.892249" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0578717 0.0254307 0.001" pos="0.35391 -0.526328 0.588373" quat="0.764009 -0.266347 -0.181528 0.558925" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0531606 0.0225187 0.001" pos="-0.192923 -0.535189 0.640771" quat="0.476123 -0.0478084 -0.0378825 0.87726" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.104665 0.0442152 0.001" pos="0.419308 -0.643614 0.581361" quat="0.946235 0.113607 0.183564 -0.24091" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0811151 0.0263126 0.001" pos="-0.00538504 -0.319116 0.596196" quat="0.463743 -0.618995 -0.341877 0.533767" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110733 0.0398633 0.001" pos="0.148302 -0.637875 0.652828" quat="0.843626 -0.110707 -0.367694 0.375287" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0635392 0.019859 0.001" pos="0.00807843 -0.326974 0.654474" quat="0.859592 -0.195061 -0.181994 0.435812" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0731774 0.0317992 0.001" pos="-0.328456 -0.403013 0.543447" quat="0.489292 -0.052377 -0.187942 0.850016" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.109411 0.0447033 0.001" pos="0.362516 -0.750545 0.537447" quat="0.793219 0.226045 0.262176 -0.50097" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.101568 0.0410341 0.001" pos="0.409713 -0.516476 0.663293" quat="0.847218 0.12862 -0.30175 0.417883" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109878 0.0356628 0.001" pos="0.118754 -0.334286 0.668284" quat="0.917044 0.136668 -0.365683 0.081413" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0934152 0.0377087 0.001" pos="-0.0682461 -0.471886 0.668186" quat="0.859282 -0.0626405 -0.261322 0.435225" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.109847 0.038702 0.001" pos="-0.320233 -0.418551 0.414607" quat="0.076617 -0.580719 -0.0810639 0.806427" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0740237 0.0252845 0.001" pos="-0.156277 -0.522699 0.634735" quat="0.480602 0.184474 -0.00164259 0.857315" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0508568 0.015685 0.001" pos="-0.0287281 -0.29486 0.536529" quat="0.376962 -0.102464 0.400938 0.828643" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0407019 0.015 0.001" pos="-0.0308643 -0.455047 0.678079" quat="-0.0936079 0.21388 0.449867 0.86204" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0608184 0.0209063 0.001" pos="-0.144201 -0.438134 0.676529" quat="0.862471 -0.133541 -0.362909 -0.326509" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0711617 0.0266807 0.001" pos="-0.0197749 -0.28008 0.606674" quat="0.403811 -0.0221463 -0.474538 0.781831" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.110358 0.0459269 0.001" pos="0.19643 -0.760931 0.542461" quat="0.959833 0.0412473 0.233003 -0.150758" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0434 0.015 0.001" pos="0.276672 -0.569292 0.643374" quat="0.477211 0.408827 0.108096 0.770354" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0892669 0.0293089 0.001" pos="0.370529 -0.483709 0.642497" quat="0.752893 -0.183651 -0.107327 0.622821" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0690188 0.0256473 0.001" pos="0.353629 -0.670873 0.671979" quat="0.842687 -0.154828 -0.181735 -0.482576" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0935457 0.0289671 0.001" pos="0.426274 -0.546708 0.58329" quat="0.8949 -0.229224 0.271691 0.269805" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0810763 0.0347428 0.001" pos="-0.325348 -0.424794 0.597855" quat="0.210939 0.362951 -0.102383 0.901825" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0928133 0.0410314 0.001" pos="0.0345586 -0.333339 0.6943" quat="0.896674 0.0244762 -0.282665 0.339818" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0609584 0.0224084 0.001" pos="0.056715 -0.317911 0.510137" quat="0.732558 -0.376494 0.253376 0.507357" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.1023 0.0441928 0.001" pos="-0.111383 -0.441498 0.599976" quat="0.73907 0.0183954 0.172564 0.650891" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0779295 0.0265909 0.001" pos="0.0323467 -0.348871 0.664891" quat="0.687523 0.260643 -0.606346 0.302856" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0546495 0.019475 0.001" pos="0.310771 -0.593077 0.695923" quat="0.0439926 0.669908 -0.025415 0.740704" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0480612 0.0198166 0.001" pos="-0.129328 -0.379726 0.634481" quat="0.949278 -0.0170659 -0.211397 0.232145" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0723197 0.0321177 0.001" pos="0.100773 -0.818652 0.617495" quat="0.654325 0.188012 -0.363189 -0.636085" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.118477 0.05 0.001" pos="-0.208714 -0.561557 0.680628" quat="0.0967504 0.126792 0.422762 0.892096" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0906783 0.0277409 0.001" pos="-0.305934 -0.545205 0.567051" quat="0.367946 -0.00391314 -0.0184016 -0.929657" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0527548 0.0193403 0.001" pos="-0.121797 -0.654824 0.667882" quat="0.781268 0.0501322 -0.414671 -0.463848" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0586794 0.0190051 0.001" pos="-0.0876931 -0.495193 0.652425" quat="0.853548 -0.0796781 -0.243789 0.453513" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0872814 0.0389807 0.001" pos="-0.106419 -0.471383 0.657356" quat="0.10975 -0.0398202 0.155263 -0.98095" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0920739 0.0322355 0.001" pos="-0.162392 -0.690857 0.681424" quat="0.550972 -0.389076 0.166153 -0.719335" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0483882 0.016135 0.001" pos="0.296857 -0.552711 0.651638" quat="0.556221 0.338893 0.11051 0.750705" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.123555 0.05 0.001" pos="-0.198261 -0.281318 0.628048" quat="0.712392 0.11622 -0.253165 0.644126" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116361 0.0408867 0.001" pos="-0.20093 -0.496392 0.678649" quat="0.472168 0.235283 0.0484982 0.848143" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.102408 0.0397808 0.001" pos="-0.30904 -0.427095 0.616787" quat="0.216955 -0.201438 -0.285114 -0.911626" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.103213 0.0446474 0.001" pos="-0.201772 -0.579651 0.535067" quat="0.108289 -0.231791 0.22621 0.939881" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.110057 0.0412891 0.001" pos="-0.0856291 -0.408086 0.700344" quat="0.943784 0.059994 -0.325049 -0.00390605" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0732076 0.0309191 0.001" pos="-0.0993403 -0.670195 0.652822" quat="0.633959 -0.435503 0.0323363 -0.638268" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0476385 0.0170494 0.001" pos="-0.0877113 -0.518255 0.61131" quat="0.679433 0.2942 0.325055 0.58835" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.114058 0.0476033 0.001" pos="-0.3393 -0.407887 0.441397" quat="0.512475 -0.163938 0.488923 0.686621" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0797979 0.0243339 0.001" pos="-0.195845 -0.575781 0.623639" quat="0.0331885 0.052958 0.246189 -0.967205" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.105441 0.0340735 0.001" pos="0.428724 -0.676182 0.655325" quat="0.87847 0.238644 -0.13393 -0.391665" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0896529 0.0305953 0.001" pos="-0.222207 -0.516429 0.685594" quat="0.750576 -0.301221 -0.347117 -0.474774" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0983014 0.0332605 0.001" pos="0.213391 -0.746684 0.542113" quat="0.951174 -0.045525 0.30481 -0.0169105" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0832938 0.0285058 0.001" pos="-0.176644 -0.595007 0.648312" quat="0.039836 0.0647778 -0.249507 0.965383" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.111182 0.0355267 0.001" pos="-0.130303 -0.421062 0.57561" quat="0.0361502 -0.137993 0.0347913 0.989162" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.102469 0.0395114 0.001" pos="-0.17477 -0.527213 0.530211" quat="0.218514 -0.329454 -0.0966713 0.913437" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0629147 0.0201373 0.001" pos="0.36737 -0.677432 0.560302" quat="0.917781 0.0246455 0.382774 -0.102737" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0622441 0.0244237 0.001" pos="0.297856 -0.536685 0.643057" quat="0.675082 0.082752 -0.0855476 0.728078" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.11355 0.0431968 0.001" pos="-0.164473 -0.713592 0.658518" quat="0.606523 -0.183033 0.0419996 -0.77257" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0751906 0.0319297 0.001" pos="-0.114126 -0.482355 0.6216" quat="0.644002 -0.165978 -0.0413299 0.745657" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0467606 0.0160028 0.001" pos="0.0666217 -0.327872 0.631162" quat="0.847909 -0.0987284 -0.520641 0.01535" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0597313 0.0242432 0.001" pos="0.39785 -0.666252 0.585817" quat="0.952533 -0.0410111 0.287033 0.0927943" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.093388 0.0335447 0.001" pos="-0.359188 -0.496778 0.474872" quat="0.277493 0.25015 0.0834759 -0.923826" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.126317 -0.338025 0.3" quat="0.925194 0 0 -0.379496" material="board"/>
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
    <body name="avocado" pos="-0.0163173 -0.378025 0.546429" quat="0.998362 0.0290497 -0.0492856 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192511 0.0192511 0.0293352" pos="0 0 -0.00376396" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164397 0.0164397 0.0281493" pos="0 0 0.00494986" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0310992 0.0018986 0.0011669 0.0508017" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0018986 0.0011669 0.0508017 0.0075944 0.00466758 0.0705043" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0075944 0.00466758 0.0705043 0.0170874 0.0105021 0.0902069" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0438671 -0.045873 0.512104" xyaxes="-0.99814 -0.0609684 0 -0.0083449 0.136618 0.990589" fovy="69.4"/>
  </worldbody>
</mujoco>
