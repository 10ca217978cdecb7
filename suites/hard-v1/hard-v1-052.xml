<mujoco model="hard-v1-052">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.331071" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.331071 0.140739 -0.543835 0.54604" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.140739 -0.543835 0.54604 0.210128 -0.487358 0.724826" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.210128 -0.487358 0.724826 0.243315 -0.505767 0.86493" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.210128 -0.487358 0.724826 0.288836 -0.483544 0.821242" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.210128 -0.487358 0.724826 0.238016 -0.411299 0.841762" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.140739 -0.543835 0.54604 0.328114 -0.507843 0.610924" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.328114 -0.507843 0.610924 0.430949 -0.474344 0.715111" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.328114 -0.507843 0.610924 0.452338 -0.433189 0.646675" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.331071 0.0490958 -0.460072 0.490462" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0490958 -0.460072 0.490462 0.0982977 -0.363685 0.547619" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0982977 -0.363685 0.547619 0.113746 -0.302465 0.614836" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0982977 -0.363685 0.547619 0.0986373 -0.278914 0.582176" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0982977 -0.363685 0.547619 0.0852507 -0.291325 0.578369" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0490958 -0.460072 0.490462 0.0731363 -0.46716 0.602535" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0731363 -0.46716 0.602535 0.117155 -0.466951 0.673116" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0731363 -0.46716 0.602535 0.0720938 -0.469577 0.671438" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.331071 -0.0569577 -0.495789 0.506452" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0569577 -0.495789 0.506452 -0.0856901 -0.3874 0.591978" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0856901 -0.3874 0.591978 -0.0939235 -0.280463 0.623088" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0856901 -0.3874 0.591978 -0.110027 -0.335461 0.674638" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0856901 -0.3874 0.591978 -0.13417 -0.327631 0.666621" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0569577 -0.495789 0.506452 -0.0733109 -0.481659 0.650594" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0733109 -0.481659 0.650594 -0.0991327 -0.425629 0.723395" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0733109 -0.481659 0.650594 -0.0564665 -0.497021 0.764814" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0733109 -0.481659 0.650594 -0.119268 -0.462532 0.731992" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0569577 -0.495789 0.506452 -0.081346 -0.409472 0.593719" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.081346 -0.409472 0.593719 -0.109065 -0.373834 0.657894" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.081346 -0.409472 0.593719 -0.107287 -0.337192 0.626935" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.331071 -0.0394525 -0.657623 0.520487" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0394525 -0.657623 0.520487 -0.0179565 -0.796265 0.62291" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.0179565 -0.796265 0.62291 -0.0153546 -0.862559 0.725281" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0179565 -0.796265 0.62291 0.0278609 -0.883145 0.706232" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0394525 -0.657623 0.520487 -0.0268443 -0.819034 0.631641" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0268443 -0.819034 0.631641 0.0329517 -0.896289 0.701675" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0268443 -0.819034 0.631641 -0.0618482 -0.953486 0.69009" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0268443 -0.819034 0.631641 -0.00266797 -0.951289 0.657228" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.072602 -0.468399 0.637847 0.0245081 -0.372293 0.64049" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0937601 0.0285512 0.001" pos="0.0262661 -0.374788 0.679354" quat="0.515058 0.150165 -0.0150257 0.843766" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0949159 0.0299734 0.001" pos="-0.023783 -0.889479 0.803053" quat="-0.362086 -0.366018 0.6414 -0.568798" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0430191 0.0160744 0.001" pos="-0.0520445 -0.9704 0.63852" quat="0.578016 0.444055 0.0942463 -0.678108" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0438843 0.018021 0.001" pos="-0.0660855 -0.320961 0.655184" quat="0.895706 0.054835 -0.31242 0.311604" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0883432 0.0321125 0.001" pos="-0.0735068 -0.899499 0.631377" quat="0.426179 0.214377 -0.190926 -0.857882" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.101547 0.0349348 0.001" pos="0.104113 -0.355659 0.654811" quat="0.708316 -0.265913 -0.379614 0.532421" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.120103 0.0432172 0.001" pos="-0.00753463 -0.985134 0.674228" quat="0.672447 0.278432 -0.0472487 -0.684148" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0999644 0.0405228 0.001" pos="-0.0811515 -1.02155 0.703274" quat="0.332128 -0.219892 0.00430196 -0.917235" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.041065 0.015 0.001" pos="-0.0668614 -0.880384 0.725967" quat="0.200579 0.0414809 -0.463911 -0.861878" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0458688 0.0154767 0.001" pos="0.18962 -0.385309 0.815734" quat="0.387585 -0.0861181 -0.242022 0.885317" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0406597 0.0152388 0.001" pos="-0.0679122 -0.876625 0.737022" quat="0.104725 -0.129998 0.193102 -0.966874" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0717257 0.0223384 0.001" pos="0.0615839 -0.439609 0.728914" quat="0.337449 0.319609 -0.360231 0.808834" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.12408 0.0376912 0.001" pos="-0.128316 -0.389976 0.804373" quat="0.457101 0.210979 -0.0888513 0.859448" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0480334 0.021264 0.001" pos="0.0215457 -0.834562 0.768034" quat="0.856854 0.241881 -0.298804 0.343528" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.106143 0.0442181 0.001" pos="-0.149896 -0.258876 0.593423" quat="0.451014 -0.28988 -0.151974 0.830337" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0859532 0.0325353 0.001" pos="-0.1927 -0.40555 0.649016" quat="0.224693 -0.123839 -0.0693645 -0.964036" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0704955 0.027026 0.001" pos="-0.020342 -0.934784 0.642368" quat="0.607894 -0.0788409 0.30403 -0.729256" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0601235 0.0196848 0.001" pos="0.466923 -0.536722 0.730345" quat="0.872046 0.0273385 -0.15609 -0.463059" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0484385 0.0213298 0.001" pos="-0.196821 -0.332995 0.65822" quat="0.0435393 0.0656844 0.0170489 -0.996744" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0701099 0.029173 0.001" pos="-0.0713652 -0.987163 0.660824" quat="0.339692 -0.0228749 -0.0597324 -0.938359" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.067718 0.0214357 0.001" pos="0.0249123 -0.509979 0.77048" quat="0.98273 0.16308 -0.0498579 -0.0718452" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.106743 0.038204 0.001" pos="-0.0623048 -0.224563 0.658976" quat="0.78072 -0.294066 -0.120284 0.538083" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0551414 0.0218989 0.001" pos="-0.13944 -0.34202 0.683671" quat="0.0223844 0.498853 0.0119236 0.866315" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.104517 0.0411413 0.001" pos="0.50988 -0.433496 0.751427" quat="0.760705 0.402561 -0.450752 0.236844" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0531418 0.022246 0.001" pos="-0.195782 -0.35219 0.670399" quat="0.164673 -0.0380975 -0.12299 -0.977908" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0480461 0.0190755 0.001" pos="0.422029 -0.404089 0.677442" quat="0.634076 0.338972 -0.137401 0.681297" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.119865 0.046214 0.001" pos="-0.11056 -0.41578 0.782253" quat="0.702809 0.0512021 -0.602102 -0.375382" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0594071 0.0254172 0.001" pos="-0.0506086 -0.259764 0.672054" quat="0.875089 -0.139841 -0.428799 0.175487" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.110267 0.0410656 0.001" pos="0.349304 -0.516034 0.783636" quat="0.250519 -0.554029 -0.165729 -0.776418" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0656168 0.0200389 0.001" pos="0.351495 -0.452628 0.784916" quat="0.932621 -0.231216 0.136315 0.241197" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0717789 0.0288093 0.001" pos="-0.00168273 -0.930864 0.642107" quat="0.643378 -0.0955039 0.40591 -0.642012" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0736896 0.0251169 0.001" pos="0.429153 -0.539227 0.612611" quat="0.960099 -0.0644917 0.15665 -0.222511" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0795926 0.0338926 0.001" pos="-0.0403353 -0.275632 0.652927" quat="0.910995 0.154868 -0.0875594 0.37207" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.101495 0.0381583 0.001" pos="-0.105287 -0.253466 0.593428" quat="0.615584 -0.289901 -0.0925869 0.726939" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11179 0.0341874 0.001" pos="-0.177098 -0.986243 0.656067" quat="0.126932 0.154204 -0.185663 -0.962101" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0701595 0.0308398 0.001" pos="-0.0419878 -0.372191 0.701206" quat="0.880796 -0.133866 -0.0544043 0.450908" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0622888 0.0245983 0.001" pos="0.223942 -0.387941 0.740571" quat="0.712418 -0.139494 0.0906269 0.681754" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116043 0.0370352 0.001" pos="0.370734 -0.526702 0.855856" quat="0.982065 0.168725 -0.00814365 -0.0837522" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0860281 0.0376268 0.001" pos="-0.100763 -0.412818 0.786015" quat="0.543667 0.0447062 -0.339524 0.766258" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0814448 0.0272866 0.001" pos="0.474731 -0.366568 0.580631" quat="0.683281 -0.386292 0.163173 0.597729" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0580113 0.0252058 0.001" pos="0.130296 -0.346422 0.663011" quat="0.711136 -0.362841 -0.367628 -0.476951" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.104213 0.0362689 0.001" pos="0.145879 -0.870961 0.717856" quat="0.890658 -0.449126 -0.0667078 0.0237371" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.089454 0.029992 0.001" pos="0.210518 -0.473018 0.915154" quat="0.208526 -0.58302 0.161619 -0.76843" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0957292 0.0306432 0.001" pos="0.346972 -0.556675 0.770048" quat="0.929746 -0.0132281 0.119091 -0.34816" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0926958 0.0313882 0.001" pos="-0.104297 -0.812355 0.739991" quat="0.0630426 0.297046 0.143364 0.941932" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.048999 0.015 0.001" pos="-0.0397345 -0.246934 0.629025" quat="0.897179 0.344132 0.0525526 0.271809" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0725044 0.031856 0.001" pos="0.462035 -0.538048 0.662261" quat="0.94083 -0.113428 0.119342 -0.296195" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.121165 0.0416993 0.001" pos="0.446743 -0.305645 0.694028" quat="0.683039 -0.113646 -0.358723 0.625988" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.119458 0.0369021 0.001" pos="-0.0598203 -0.214807 0.650144" quat="0.811816 -0.149002 -0.0142118 0.564403" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.045025 0.0150061 0.001" pos="-0.117787 -0.954014 0.693098" quat="0.0624948 -0.0896565 0.345816 -0.931916" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.108215 0.0450811 0.001" pos="-0.155284 -0.346356 0.718518" quat="0.574346 0.132023 0.251487 0.767757" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0774719 0.0322211 0.001" pos="0.428772 -0.432163 0.715804" quat="0.660928 0.450124 -0.348933 0.488681" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0455917 0.0197393 0.001" pos="-0.0216838 -0.987231 0.667006" quat="0.898511 0.0529206 0.14826 -0.409752" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0834682 0.0302888 0.001" pos="-0.0758988 -0.886958 0.625831" quat="0.450352 0.016346 0.170888 -0.876192" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0658698 0.0295681 0.001" pos="-0.13608 -0.973728 0.670243" quat="0.179332 0.0581713 0.333439 -0.923729" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0580405 0.0257744 0.001" pos="-0.00624436 -0.941617 0.665981" quat="0.583966 0.108196 0.0266807 -0.804093" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0522819 0.0175544 0.001" pos="0.505078 -0.46336 0.675571" quat="0.738188 -0.589082 -0.0296402 -0.327387" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.044697 0.0187036 0.001" pos="0.160711 -0.276278 0.593107" quat="0.881432 0.356468 0.235431 0.201444" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0552195 0.0217293 0.001" pos="0.418496 -0.413245 0.688104" quat="0.733452 -0.220876 -0.16706 0.620768" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.121515 0.05 0.001" pos="-0.115 -0.572746 0.812433" quat="0.697845 -0.169249 -0.266241 -0.643027" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.065131 0.0270339 0.001" pos="0.349418 -0.512172 0.728492" quat="0.019476 -0.61077 0.157899 -0.77566" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0725218 0.0272551 0.001" pos="0.040344 -0.548285 0.667236" quat="0.530668 0.187387 -0.4383 -0.700835" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0648073 0.0208716 0.001" pos="0.148722 -0.478815 0.691735" quat="0.982607 0.120693 -0.134619 -0.0423684" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0686516 0.0292215 0.001" pos="-0.0889355 -0.935086 0.753307" quat="0.0195071 -0.541791 0.0800744 -0.836463" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0888556 0.0371434 0.001" pos="0.0518044 -0.568694 0.678857" quat="0.61193 -0.163899 0.0407829 -0.772668" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0517658 0.0159673 0.001" pos="0.098716 -0.527391 0.680172" quat="0.659014 -0.159243 -0.143815 -0.720874" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121302 0.037869 0.001" pos="-0.151139 -0.234727 0.738034" quat="0.412504 0.346345 -0.399253 0.741945" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.114636 0.0473351 0.001" pos="-0.0345612 -1.02717 0.557074" quat="0.504618 0.349785 0.245526 -0.750152" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11986 0.0485416 0.001" pos="0.491574 -0.453341 0.755746" quat="0.862271 -0.0676021 -0.498975 -0.0542534" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0842783 0.0373669 0.001" pos="0.444258 -0.369684 0.580483" quat="0.758408 -0.076382 0.337763 0.552177" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.106047 0.0347241 0.001" pos="0.33859 -0.573715 0.84687" quat="0.943456 -0.13379 0.0565954 -0.297972" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0949957 0.0289261 0.001" pos="-0.0283844 -0.269815 0.657663" quat="0.814875 0.43465 0.0237534 0.382745" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.103865 0.0340001 0.001" pos="-0.0214326 -0.282287 0.611588" quat="0.114134 0.163487 -0.0605457 0.978049" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.060404 0.0260546 0.001" pos="-0.111259 -0.264566 0.650577" quat="0.69206 0.0969495 0.304128 0.647426" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0909655 0.0329027 0.001" pos="0.103711 -0.946018 0.640447" quat="0.890209 0.203482 0.251159 -0.321001" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0949358 0.0289805 0.001" pos="0.101749 -0.229309 0.494341" quat="0.747517 -0.0678872 0.428883 0.502662" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.108232 0.0451579 0.001" pos="-0.0385612 -0.977614 0.760481" quat="0.443461 -0.114833 -0.323661 -0.827889" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.04818 0.015 0.001" pos="-0.139055 -0.455455 0.762232" quat="0.372718 -0.212464 -0.349923 -0.832763" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0412364 0.0179465 0.001" pos="0.434797 -0.440818 0.588011" quat="0.850509 0.10249 0.497706 0.135716" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.113353 0.0484877 0.001" pos="-0.129603 -0.325694 0.655225" quat="0.454348 -0.393815 -0.20718 0.771722" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0644346 0.0247898 0.001" pos="-0.0094064 -1.00995 0.670822" quat="0.838978 -0.355261 0.274695 -0.307325" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0725344 0.0290372 0.001" pos="-0.116663 -0.253113 0.701353" quat="0.39054 0.465264 -0.262298 0.749805" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0454054 0.0153175 0.001" pos="-0.153494 -0.425354 0.702515" quat="0.354113 -0.162193 -0.0571047 0.919259" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0616517 0.0196616 0.001" pos="0.00376509 -0.948338 0.678022" quat="0.595887 0.0449742 0.206748 -0.774694" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106033 0.0319254 0.001" pos="0.484265 -0.57453 0.757171" quat="0.83569 -0.147913 -0.116608 -0.515894" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0719236 0.0222072 0.001" pos="-0.0463365 -0.356578 0.723038" quat="0.87785 0.181858 0.0921214 0.433383" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0831 0.0348658 0.001" pos="-0.150173 -0.496762 0.778405" quat="-0.0571151 -0.195526 0.349463 -0.91454" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0492754 0.0172343 0.001" pos="-0.110638 -0.296335 0.559186" quat="0.409973 -0.41295 0.112018 0.80551" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.102352 0.0315814 0.001" pos="0.24263 -0.529491 0.91884" quat="0.254907 -0.488009 -0.034517 -0.834073" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0792325 0.0266606 0.001" pos="0.0204493 -0.230354 0.56197" quat="0.270422 -0.109567 0.00894897 0.956445" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0547735 0.0181484 0.001" pos="0.270156 -0.4229 0.837919" quat="0.657905 0.168052 -0.176391 0.712604" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0811018 0.0337827 0.001" pos="0.0910119 -0.823742 0.724694" quat="0.952522 -0.0351773 -0.259276 0.155692" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0949431 0.0313425 0.001" pos="0.50129 -0.515454 0.647906" quat="0.956774 0.162121 0.159795 -0.181011" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0663512 0.026872 0.001" pos="-0.103907 -0.360111 0.679993" quat="0.667742 0.00688369 0.302098 0.680302" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0671151 0.0290659 0.001" pos="0.0316975 -0.78085 0.710025" quat="0.89218 -0.0379248 -0.387327 0.229246" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0629526 0.0237996 0.001" pos="0.304057 -0.446972 0.823549" quat="0.938426 -0.314854 -0.0894396 -0.110562" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0840819 0.031583 0.001" pos="-0.0797371 -0.250317 0.642056" quat="0.779692 -0.158124 0.00117964 0.605868" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0745267 0.0271893 0.001" pos="-0.0888581 -0.273992 0.568511" quat="0.62455 -0.452333 0.0455922 0.635023" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.107199 0.0324134 0.001" pos="0.416392 -0.364216 0.681455" quat="0.741221 -0.159286 -0.134943 0.637973" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0867326 0.0275046 0.001" pos="0.285105 -0.387198 0.820639" quat="0.740302 0.184446 -0.00106338 0.646476" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0821534 0.0278245 0.001" pos="0.0122131 -0.961482 0.735357" quat="0.779229 0.019541 -0.564903 -0.270748" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0895037 0.0331997 0.001" pos="-0.215348 -0.449585 0.697134" quat="0.00126907 -0.156873 -0.429327 0.88942" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0494901 0.0220246 0.001" pos="-0.123457 -0.501428 0.73197" quat="0.137593 -0.163641 -0.227256 -0.950076" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.100281 0.0352644 0.001" pos="0.339494 -0.453655 0.830691" quat="0.927819 -0.344982 -0.0857221 -0.1131" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.105243 0.0382444 0.001" pos="0.0698589 -0.974575 0.64039" quat="0.734974 0.366676 0.0916325 -0.562997" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.111324 0.0366577 0.001" pos="-0.109426 -0.932167 0.691034" quat="0.360397 -0.00509767 0.143196 -0.921728" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0788888 0.0291909 0.001" pos="0.37351 -0.403616 0.647979" quat="0.735821 0.139027 0.104677 0.654433" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0645393 0.0240645 0.001" pos="0.287703 -0.442474 0.883561" quat="0.839399 -0.273037 -0.266101 0.387363" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0887487 0.0308621 0.001" pos="-0.0376398 -0.229349 0.558414" quat="0.8737 -0.0597565 0.312883 0.36767" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.118674 0.0400824 0.001" pos="0.00522275 -0.225626 0.628515" quat="0.298082 -0.0722579 -0.382888 0.871391" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0786104 0.0320558 0.001" pos="-0.193354 -0.334154 0.663627" quat="0.104487 0.1714 -0.439147 0.875702" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0633399 0.0261578 0.001" pos="0.360239 -0.489308 0.789534" quat="0.960084 -0.18431 0.210389 0.00207382" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0555461 0.0213477 0.001" pos="0.457441 -0.369877 0.615976" quat="0.649789 -0.337557 -0.0188187 0.68079" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0925938 0.0400405 0.001" pos="0.274144 -0.605074 0.852355" quat="0.778331 0.238396 -0.197287 -0.546302" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.123984 0.0419635 0.001" pos="0.20554 -0.531185 0.907283" quat="0.335912 -0.425093 -0.243206 -0.804556" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0618887 0.0190139 0.001" pos="0.00170743 -0.971366 0.663778" quat="0.923023 0.036977 0.0617679 -0.377949" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0589517 0.0204749 0.001" pos="0.259826 -0.577167 0.867121" quat="0.779259 -0.0937947 0.0315691 -0.618838" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0786424 0.0305596 0.001" pos="-0.0445882 -0.912681 0.732189" quat="0.193119 -0.429202 0.228439 -0.852236" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.115792 0.049663 0.001" pos="-0.228719 -0.52614 0.711874" quat="0.244716 -7.78606e-05 0.157516 -0.956715" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.097218 0.0376603 0.001" pos="-0.192205 -0.266349 0.642033" quat="0.365219 -0.0214929 0.346955 0.863583" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0500619 0.0218214 0.001" pos="-0.136709 -0.267002 0.643153" quat="0.691031 -0.0544867 0.206539 0.690542" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.107917 0.0403191 0.001" pos="-0.0991312 -0.208505 0.524222" quat="0.616855 -0.312811 0.321092 0.646946" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.103159 0.0401103 0.001" pos="0.24584 -0.384932 0.808482" quat="0.770464 -0.118483 -0.305396 0.546882" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.105912 0.0422522 0.001" pos="0.0353885 -0.961678 0.621338" quat="0.748142 0.145126 0.231233 -0.604775" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0410422 0.0183832 0.001" pos="0.22874 -0.549505 0.781339" quat="0.746766 -0.0107889 -0.0535102 -0.662842" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0439964 0.015 0.001" pos="0.121002 -0.298688 0.621269" quat="0.615641 0.558269 -0.304267 0.465557" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0945627 0.032526 0.001" pos="0.0962988 -0.287551 0.675905" quat="0.420394 0.559633 -0.294916 0.650464" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0588644 0.0240671 0.001" pos="-0.0328263 -0.239745 0.615018" quat="0.955718 0.013379 0.061183 0.287542" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0625714 0.0257908 0.001" pos="-0.137452 -0.27814 0.63454" quat="0.502571 -0.212789 -0.0119309 0.837855" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.045593 0.0185021 0.001" pos="0.0912421 -0.507479 0.707641" quat="0.515337 -0.202227 -0.313166 -0.77166" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0658877 0.0225547 0.001" pos="-0.0429063 -0.794655 0.750491" quat="0.362195 0.452105 -0.055162 0.813249" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.102347 0.0369987 0.001" pos="-0.0280321 -0.994748 0.720568" quat="0.475885 -0.116999 0.0448655 -0.870535" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0494689 0.0204989 0.001" pos="-0.0819516 -0.32102 0.679456" quat="0.774498 -0.278296 -0.567422 0.0271315" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0964256 0.0299218 0.001" pos="-0.0110619 -0.982381 0.55836" quat="0.680637 0.154313 0.496265 -0.516375" material="leaf"/>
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
    <body name="avocado" pos="0.0390895 -0.360366 0.563624" quat="0.998517 -0.0118187 -0.0531409 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188935 0.0188935 0.0249138" pos="0 0 -0.00415506" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154253 0.0154253 0.0236047" pos="0 0 0.00546419" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0270689 -0.000706301 -0.00152849 0.0439381" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000706301 -0.00152849 0.0439381 -0.0028252 -0.00611394 0.0608072" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0028252 -0.00611394 0.0608072 -0.00635671 -0.0137564 0.0776763" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0350795 0.026283 0.510097" xyaxes="-0.999946 -0.0103708 0 -0.00142209 0.137118 0.990554" fovy="69.4"/>
  </worldbody>
</mujoco>
