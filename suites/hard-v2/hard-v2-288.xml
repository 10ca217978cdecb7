<mujoco model="hard-v2-288">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.295785" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.295785 0.125448 -0.54221 0.51313" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.125448 -0.54221 0.51313 0.172119 -0.507385 0.695802" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.172119 -0.507385 0.695802 0.231504 -0.532658 0.802494" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.172119 -0.507385 0.695802 0.219409 -0.43351 0.811291" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.125448 -0.54221 0.51313 0.189124 -0.584881 0.644238" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.189124 -0.584881 0.644238 0.262067 -0.561976 0.724366" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.189124 -0.584881 0.644238 0.222743 -0.569139 0.75638" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.189124 -0.584881 0.644238 0.221914 -0.553244 0.737242" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.295785 -0.0274134 -0.466731 0.479323" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0274134 -0.466731 0.479323 -0.066419 -0.466934 0.621202" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.066419 -0.466934 0.621202 -0.0660831 -0.475481 0.724842" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.066419 -0.466934 0.621202 -0.0812029 -0.410149 0.708409" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.066419 -0.466934 0.621202 -0.0670605 -0.492228 0.711077" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0274134 -0.466731 0.479323 -0.0344985 -0.376197 0.559173" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0344985 -0.376197 0.559173 -0.0159956 -0.322172 0.624358" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0344985 -0.376197 0.559173 -0.0310237 -0.296948 0.58368" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0344985 -0.376197 0.559173 -0.0562726 -0.308446 0.579168" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.295785 -0.0670221 -0.585239 0.42407" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0670221 -0.585239 0.42407 -0.171058 -0.58043 0.478112" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.171058 -0.58043 0.478112 -0.248667 -0.542963 0.500524" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.171058 -0.58043 0.478112 -0.235984 -0.59192 0.527701" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.171058 -0.58043 0.478112 -0.239805 -0.546398 0.503673" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0670221 -0.585239 0.42407 -0.188188 -0.645118 0.436892" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.188188 -0.645118 0.436892 -0.268399 -0.676876 0.409816" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.188188 -0.645118 0.436892 -0.272084 -0.658874 0.482236" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.188188 -0.645118 0.436892 -0.274336 -0.649557 0.468859" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.295785 0.0560169 -0.659599 0.562627" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0560169 -0.659599 0.562627 0.136432 -0.642244 0.751684" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.136432 -0.642244 0.751684 0.229522 -0.650683 0.850444" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.136432 -0.642244 0.751684 0.234663 -0.639851 0.848002" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.136432 -0.642244 0.751684 0.229261 -0.667631 0.866172" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0560169 -0.659599 0.562627 0.178702 -0.690448 0.768579" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.178702 -0.690448 0.768579 0.257217 -0.654128 0.894621" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.178702 -0.690448 0.768579 0.214091 -0.648609 0.906361" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.178702 -0.690448 0.768579 0.201685 -0.649809 0.909339" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0560169 -0.659599 0.562627 0.115279 -0.642244 0.802868" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.115279 -0.642244 0.802868 0.101944 -0.628188 0.924518" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.115279 -0.642244 0.802868 0.103939 -0.678957 0.925189" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.115279 -0.642244 0.802868 0.11057 -0.668803 0.924907" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.0812029 -0.410149 0.708409 0.0475982 -0.354325 0.695035" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.109784 0.0334701 0.001" pos="0.0580047 -0.237479 0.523501" quat="0.904674 -0.197979 0.187932 0.327187" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0695604 0.0268651 0.001" pos="-0.293052 -0.556303 0.481717" quat="0.134114 -0.286568 -0.27086 0.909135" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0996485 0.0373907 0.001" pos="0.114827 -0.789049 0.906716" quat="0.708007 0.201904 -0.15687 -0.658295" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0784288 0.033196 0.001" pos="0.202642 -0.657211 0.762422" quat="0.668778 -0.0491263 -0.28354 -0.685513" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0990454 0.043635 0.001" pos="-0.247765 -0.442504 0.460038" quat="0.64147 -0.175069 0.0454096 0.745523" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0996595 0.0399698 0.001" pos="0.128974 -0.617399 0.787191" quat="0.266916 -0.256209 -0.206043 -0.905902" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109099 0.0481967 0.001" pos="-0.326494 -0.539888 0.403911" quat="-0.0984143 -0.420415 -0.233415 0.871254" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0718884 0.0275746 0.001" pos="-0.306667 -0.592732 0.477175" quat="0.0194664 0.30475 0.0454254 -0.951149" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0821926 0.0366178 0.001" pos="0.188986 -0.485634 0.876165" quat="0.414229 0.331188 -0.273305 0.802517" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0808225 0.0255572 0.001" pos="0.264275 -0.477627 0.703073" quat="0.865802 -0.00665759 0.108412 0.488456" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.117152 0.0435906 0.001" pos="-0.0110951 -0.236081 0.48654" quat="0.78702 0.167998 0.489718 0.335489" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0510727 0.0228622 0.001" pos="0.261289 -0.608475 0.839788" quat="0.842589 0.116438 0.192928 0.489148" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.048847 0.0160756 0.001" pos="-0.229157 -0.692478 0.369432" quat="0.434934 0.532168 0.108245 -0.718271" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0741237 0.0287756 0.001" pos="-0.157729 -0.451737 0.658626" quat="-0.0235442 0.0870969 0.332701 0.938706" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0585709 0.0214252 0.001" pos="0.150608 -0.411724 0.775144" quat="0.368166 0.189028 0.201941 0.887661" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0504357 0.0208189 0.001" pos="0.172818 -0.659322 0.931053" quat="0.967856 -0.185814 -0.168632 0.0170509" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.094581 0.0311899 0.001" pos="-0.0452449 -0.233251 0.497204" quat="0.45643 -0.476959 0.072298 0.747633" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.11347 0.05 0.001" pos="0.316946 -0.595654 0.817616" quat="0.905956 0.309082 0.182939 0.224153" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.124881 0.0445464 0.001" pos="0.0701411 -0.757644 0.953182" quat="0.603198 -0.123654 -0.118819 -0.778938" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0543351 0.0231142 0.001" pos="0.134758 -0.617729 0.928523" quat="0.835811 0.0137088 -0.324467 0.442666" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0704311 0.0219829 0.001" pos="0.126363 -0.620723 0.93725" quat="0.188755 0.153409 -0.0797485 0.966684" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.110402 0.0489278 0.001" pos="0.277817 -0.567239 0.860497" quat="0.848387 0.330722 0.188285 0.367984" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115651 0.0432883 0.001" pos="-0.0119387 -0.637206 0.920763" quat="0.135307 0.0849621 -0.392861 0.905612" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.115495 0.0490628 0.001" pos="0.270832 -0.419423 0.854069" quat="0.784662 -0.187066 -0.363036 0.466387" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119911 0.0362526 0.001" pos="0.357272 -0.517668 0.763198" quat="0.943709 0.307386 0.121706 0.010679" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.079321 0.0321463 0.001" pos="0.224858 -0.58533 0.898595" quat="0.742142 0.0959302 -0.29314 0.595056" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10166 0.0414381 0.001" pos="-0.297138 -0.601388 0.434599" quat="-0.0532145 0.313813 -0.355358 -0.878869" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0512895 0.0163572 0.001" pos="0.046586 -0.666914 0.852977" quat="0.103849 -0.0277812 -0.302379 -0.947106" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0838257 0.0332401 0.001" pos="0.199815 -0.704762 0.933865" quat="0.974 -0.0259009 -0.099149 -0.202044" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0543423 0.0186411 0.001" pos="-0.196637 -0.50089 0.496766" quat="0.694467 -0.0392704 -0.163271 0.699654" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11066 0.0491045 0.001" pos="0.189991 -0.573854 0.964098" quat="0.387191 0.287382 -0.0655722 0.87361" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.053515 0.0232447 0.001" pos="-0.261659 -0.587734 0.458943" quat="0.276581 0.149648 0.386212 -0.867149" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0738233 0.0312629 0.001" pos="-0.141479 -0.517845 0.73053" quat="0.233878 -0.145305 0.153408 -0.949028" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0833997 0.0260836 0.001" pos="0.307468 -0.434308 0.776833" quat="0.894896 -0.436211 0.0335712 0.0880571" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0477198 0.0151788 0.001" pos="0.277474 -0.639638 0.842221" quat="0.954504 0.157992 0.164983 0.191679" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105519 0.0359607 0.001" pos="0.248755 -0.544615 0.884709" quat="0.632237 0.552757 0.392666 0.3749" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114123 0.0388148 0.001" pos="0.197421 -0.698064 0.953573" quat="0.563905 -0.241978 -0.49816 -0.612613" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.118469 0.0394321 0.001" pos="0.183041 -0.733453 0.909426" quat="0.879239 0.0469299 -0.253211 -0.400774" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.109003 0.0334881 0.001" pos="-0.100656 -0.252548 0.480441" quat="0.326636 -0.454498 0.0455028 0.827448" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0485347 0.0200021 0.001" pos="0.00684534 -0.298207 0.568131" quat="0.85835 -0.095317 0.192484 0.46594" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0603813 0.0211988 0.001" pos="0.280076 -0.683987 0.816606" quat="0.897508 0.357291 0.150583 -0.210113" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0917183 0.0348987 0.001" pos="0.31753 -0.627689 0.78646" quat="0.941744 0.210971 0.261918 0.00294682" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.11314 0.04319 0.001" pos="0.0207337 -0.585347 0.717478" quat="0.862185 0.314974 -0.161389 -0.362467" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.10301 0.0395048 0.001" pos="-0.150632 -0.400362 0.749233" quat="0.36627 -0.0881763 -0.58672 0.71682" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0702358 0.0256702 0.001" pos="-0.0575186 -0.453808 0.777677" quat="0.794811 -0.0849063 -0.471427 -0.372588" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0546877 0.0236844 0.001" pos="-0.133769 -0.466895 0.667675" quat="0.107333 -0.178537 -0.0166424 -0.97792" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0980261 0.041265 0.001" pos="0.218671 -0.357815 0.727774" quat="0.736514 -0.193279 0.0567085 0.645735" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0688285 0.0295676 0.001" pos="0.188632 -0.648352 0.931731" quat="0.972766 0.119675 -0.160964 0.116169" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0654814 0.0239399 0.001" pos="0.28793 -0.651904 0.880344" quat="0.989687 0.140546 0.00778308 0.0265834" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0507491 0.0208121 0.001" pos="0.282509 -0.448162 0.815774" quat="0.964089 -0.240136 -0.0263251 -0.110334" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0933396 0.0313149 0.001" pos="0.273813 -0.466375 0.705329" quat="0.864925 0.0934577 0.16377 0.465135" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0875688 0.0310858 0.001" pos="0.124989 -0.589779 0.877411" quat="0.403509 0.0491452 -0.0972643 0.908463" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0974464 0.0415772 0.001" pos="0.331389 -0.72839 0.869509" quat="0.856382 0.411239 -0.139929 -0.279127" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10488 0.0390511 0.001" pos="-0.248938 -0.685277 0.304629" quat="0.48195 0.452459 0.44214 -0.606232" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118183 0.05 0.001" pos="0.258114 -0.443574 0.678906" quat="0.826299 0.0224355 0.117382 0.550407" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.121878 0.05 0.001" pos="0.344595 -0.692614 0.789323" quat="0.820984 -0.496319 0.281761 -0.0162312" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0608674 0.0269196 0.001" pos="0.261819 -0.401076 0.759979" quat="0.709017 -0.584324 -0.0664023 0.389167" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0848322 0.0343148 0.001" pos="0.156263 -0.59031 0.960552" quat="0.76643 -0.373468 -0.437943 0.285152" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.102611 0.0358996 0.001" pos="0.117915 -0.794831 0.917744" quat="0.724159 -0.184119 0.189198 -0.637102" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0613757 0.0256219 0.001" pos="-0.284686 -0.630226 0.551905" quat="0.542522 0.350958 -0.435018 0.627103" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0801366 0.0268814 0.001" pos="0.267016 -0.560144 0.890942" quat="0.723967 0.182043 0.175314 0.64187" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.10278 0.0370925 0.001" pos="-0.317317 -0.594141 0.388518" quat="0.312018 -0.131533 0.0870437 0.936892" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0696543 0.0228266 0.001" pos="-0.259929 -0.713987 0.534517" quat="0.57634 -0.372129 -0.174589 -0.706308" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.095347 0.0287913 0.001" pos="-0.345856 -0.638952 0.385499" quat="0.140994 -0.395034 0.19481 0.886633" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.113949 0.0402518 0.001" pos="0.262474 -0.432529 0.716978" quat="0.691152 -0.423767 -0.219157 0.542864" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0518071 0.0227219 0.001" pos="0.245545 -0.701035 0.836728" quat="0.835733 0.0765861 -0.0923058 -0.535878" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.10306 0.0435768 0.001" pos="0.142151 -0.590523 0.813196" quat="0.360145 -0.201443 -0.551326 -0.72509" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0944262 0.0329444 0.001" pos="0.293787 -0.61377 0.867517" quat="0.754022 -0.617927 -0.132974 0.178701" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113033 0.0446877 0.001" pos="0.22373 -0.758799 0.856702" quat="0.76944 -0.049407 -0.179738 -0.610913" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0845414 0.0343364 0.001" pos="0.278929 -0.71676 0.936202" quat="0.91065 -0.0190552 -0.173702 -0.374407" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0585311 0.0192456 0.001" pos="-0.0649899 -0.274961 0.606089" quat="0.434101 -0.048202 -0.0078437 0.89954" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.067802 0.0284139 0.001" pos="-0.147911 -0.363586 0.692977" quat="0.311566 0.0104654 0.329032 0.891378" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.11101 0.0344889 0.001" pos="0.317575 -0.600029 0.818113" quat="0.772327 0.569742 0.240782 0.14467" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118264 0.048053 0.001" pos="-0.394145 -0.655425 0.448379" quat="0.0367734 0.163874 0.278953 0.945504" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0535183 0.0205556 0.001" pos="0.213149 -0.624138 0.911129" quat="0.479388 0.336441 -0.531351 0.612096" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0607167 0.0197984 0.001" pos="0.0361692 -0.274461 0.597239" quat="0.918854 0.0134961 0.199897 0.339952" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0901894 0.035429 0.001" pos="0.0531945 -0.601062 0.974403" quat="0.479426 -0.170127 -0.676775 0.532149" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0475863 0.0192171 0.001" pos="-0.263501 -0.634858 0.495834" quat="0.460545 0.00492546 0.431651 -0.775597" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0963043 0.0398368 0.001" pos="0.183541 -0.592974 0.945883" quat="0.901574 -0.101107 -0.276256 0.317213" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0853158 0.0264976 0.001" pos="0.126471 -0.646895 0.950669" quat="0.0196185 0.270015 0.00552637 0.96264" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0570994 0.0225458 0.001" pos="0.262535 -0.638461 0.833916" quat="0.949975 0.222705 0.0988524 0.195391" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0556284 0.0221261 0.001" pos="0.212844 -0.716369 0.915577" quat="0.628335 -0.386871 -0.0187243 -0.674667" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.106734 0.0394734 0.001" pos="0.241257 -0.53851 0.884693" quat="0.670318 0.188313 0.138155 0.704362" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0404112 0.015 0.001" pos="0.304984 -0.682024 0.891376" quat="0.883141 0.388693 -0.0773146 -0.251002" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.094263 0.0285238 0.001" pos="0.198926 -0.464798 0.778384" quat="0.586149 0.217805 0.115029 0.771854" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0809984 0.0333912 0.001" pos="0.338758 -0.63676 0.852203" quat="0.970123 0.137455 0.181225 0.0844152" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0646641 0.027174 0.001" pos="0.198254 -0.703576 0.864168" quat="0.62625 -0.296598 -0.155278 -0.704081" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.121391 0.05 0.001" pos="0.0986582 -0.498423 0.894083" quat="0.674844 0.117389 0.0383033 0.727556" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.118011 0.05 0.001" pos="0.369659 -0.514364 0.662326" quat="0.894852 0.322005 0.294462 0.0940497" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.118616 0.05 0.001" pos="0.367507 -0.522689 0.655912" quat="0.940384 0.172431 0.270402 0.113262" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0689778 0.027153 0.001" pos="-0.219266 -0.60774 0.607063" quat="0.738599 -0.200666 -0.57591 -0.287284" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0770546 0.0280773 0.001" pos="0.211729 -0.599719 0.917932" quat="0.668958 0.120989 -0.416914 0.603356" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.101813 0.0314059 0.001" pos="0.284666 -0.595466 0.844799" quat="0.929533 0.178074 0.0894187 0.310261" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0466627 0.0169181 0.001" pos="-0.0132998 -0.35243 0.676408" quat="0.662947 -0.298069 -0.430501 -0.535094" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0859907 0.0310939 0.001" pos="0.267007 -0.749435 0.82913" quat="0.801421 -0.321686 0.300689 -0.404757" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.124508 0.0405722 0.001" pos="-0.356872 -0.592911 0.358377" quat="0.343475 -0.147134 0.190413 0.90781" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0470821 0.015 0.001" pos="-0.0707991 -0.411735 0.681061" quat="0.588827 0.342019 0.13825 0.719161" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0622029 0.0202296 0.001" pos="0.307326 -0.62289 0.848592" quat="0.939368 0.150736 0.214987 0.220563" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.110657 0.0344017 0.001" pos="0.265677 -0.535722 0.854734" quat="0.835474 0.0308225 -0.0703315 0.544138" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0929587 0.0369201 0.001" pos="-0.279293 -0.601054 0.562915" quat="0.192351 -0.38172 0.0275833 -0.90362" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.123483 0.0432897 0.001" pos="-0.0340389 -0.64359 0.943739" quat="0.0528665 -0.075859 0.0328452 -0.995174" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0916207 0.027495 0.001" pos="0.273695 -0.604383 0.832297" quat="0.941199 -0.0783841 0.00311203 0.32862" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0636567 0.0249227 0.001" pos="0.031624 -0.708244 0.92691" quat="0.18977 -0.0526172 0.125114 -0.972402" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.124703 0.05 0.001" pos="-0.19374 -0.42513 0.670027" quat="0.153306 0.143844 0.0196828 0.977455" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.105099 0.038002 0.001" pos="0.297647 -0.503957 0.656254" quat="0.900658 -0.294315 0.0100852 0.319517" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.120704 0.05 0.001" pos="-0.0625338 -0.369722 0.756498" quat="0.577418 0.427286 0.055225 0.693516" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106878 0.0475847 0.001" pos="0.324822 -0.608414 0.80484" quat="0.91595 0.250972 0.239127 0.202157" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.101694 0.0430047 0.001" pos="0.313705 -0.598636 0.795788" quat="0.885237 0.359178 0.259599 0.141267" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.108024 0.0445782 0.001" pos="0.309375 -0.719462 0.931816" quat="0.898092 -0.295004 -0.0361867 -0.324182" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0974111 0.0294577 0.001" pos="-0.247577 -0.744095 0.338009" quat="0.487252 0.485586 0.0150527 -0.725648" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0822214 0.0260817 0.001" pos="0.207536 -0.559942 0.849851" quat="0.75992 -0.0687611 -0.319459 0.561907" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0436856 0.018111 0.001" pos="0.165003 -0.651601 0.938384" quat="0.0249143 -0.28488 0.00567564 -0.958223" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.105224 0.0400767 0.001" pos="0.106121 -0.791312 0.89313" quat="0.69613 0.120772 -0.0836251 -0.702726" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0455973 0.015 0.001" pos="0.178999 -0.572686 0.762371" quat="0.553476 -0.181031 -0.0200673 -0.812705" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0682212 0.022206 0.001" pos="0.276241 -0.526183 0.717355" quat="0.989354 -0.0186477 0.135896 -0.0486119" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0988886 0.0353522 0.001" pos="0.0577574 -0.769651 0.928251" quat="0.506666 -0.106895 0.148768 -0.842455" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0425819 0.0176364 0.001" pos="-0.0613636 -0.275015 0.62743" quat="0.245609 0.419794 -0.0564587 0.87193" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0909877 -0.325084 0.3" quat="0.977811 0 0 -0.209489" material="board"/>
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
    <body name="avocado" pos="0.0190123 -0.365084 0.603166" quat="0.998689 -0.00969705 0.050255 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175719 0.0175719 0.0214905" pos="0 0 -0.00844758" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0112043 0.0112043 0.0188289" pos="0 0 0.0111091" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0279381 0.00213437 0.000994428 0.050114" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00213437 0.000994428 0.050114 0.00853747 0.00397771 0.0722899" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00853747 0.00397771 0.0722899 0.0192093 0.00894985 0.0944659" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0224211 -0.0870858 0.571896" xyaxes="-0.99944 0.0334516 0 0.00182529 0.0545345 0.99851" fovy="69.4"/>
  </worldbody>
</mujoco>
