<mujoco model="hard-v2-052">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.303208" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.303208 -0.0609525 -0.546661 0.43497" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0609525 -0.546661 0.43497 -0.155059 -0.618161 0.475266" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.155059 -0.618161 0.475266 -0.220808 -0.624159 0.535663" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.155059 -0.618161 0.475266 -0.216821 -0.669709 0.471357" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0609525 -0.546661 0.43497 -0.0529784 -0.552787 0.535478" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0529784 -0.552787 0.535478 -0.0745638 -0.57769 0.59123" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0529784 -0.552787 0.535478 -0.0343866 -0.52652 0.596507" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0529784 -0.552787 0.535478 -0.08387 -0.520364 0.601867" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0609525 -0.546661 0.43497 -0.0443818 -0.579291 0.552824" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0443818 -0.579291 0.552824 -0.0832471 -0.557094 0.628423" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0443818 -0.579291 0.552824 -0.0237529 -0.564606 0.623622" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.303208 0.010725 -0.590096 0.436648" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.010725 -0.590096 0.436648 -0.0558225 -0.60422 0.512064" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0558225 -0.60422 0.512064 -0.0899814 -0.573333 0.569121" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0558225 -0.60422 0.512064 -0.0941928 -0.572767 0.570128" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.010725 -0.590096 0.436648 0.0372889 -0.583311 0.560153" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0372889 -0.583311 0.560153 0.0156927 -0.54692 0.629402" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0372889 -0.583311 0.560153 0.024156 -0.560515 0.635658" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.010725 -0.590096 0.436648 -0.0509346 -0.675386 0.491166" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0509346 -0.675386 0.491166 -0.119318 -0.687112 0.535591" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0509346 -0.675386 0.491166 -0.0669533 -0.744622 0.511002" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.303208 0.101554 -0.562672 0.536503" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.101554 -0.562672 0.536503 0.215275 -0.66007 0.659096" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.215275 -0.66007 0.659096 0.287288 -0.65872 0.76609" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.215275 -0.66007 0.659096 0.260464 -0.664492 0.799528" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.101554 -0.562672 0.536503 0.192356 -0.63934 0.643199" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.192356 -0.63934 0.643199 0.274923 -0.67906 0.681061" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.192356 -0.63934 0.643199 0.280012 -0.685004 0.676222" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.101554 -0.562672 0.536503 0.111198 -0.647038 0.691974" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.111198 -0.647038 0.691974 0.177384 -0.68373 0.786135" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.111198 -0.647038 0.691974 0.130402 -0.632078 0.828212" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.111198 -0.647038 0.691974 0.077364 -0.663614 0.815335" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.303208 -0.00363995 -0.417084 0.538791" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.00363995 -0.417084 0.538791 -0.0405203 -0.328043 0.595763" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.00363995 -0.417084 0.538791 -0.0980432 -0.339248 0.665639" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.118161 -0.641614 0.741372 0.0284033 -0.346541 0.721622" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0447082 0.0189828 0.001" pos="-0.10493 -0.526731 0.538646" quat="0.562711 -0.0882859 0.178074 0.802404" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0625126 0.0274584 0.001" pos="-0.0750089 -0.480298 0.634958" quat="0.742587 0.0413095 -0.0195923 0.668188" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.106247 0.0391702 0.001" pos="0.0554621 -0.473548 0.612032" quat="0.864267 -0.282329 -0.0782734 0.408907" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0926247 0.0393685 0.001" pos="0.145328 -0.782572 0.800934" quat="0.609819 0.0644466 -0.25015 -0.749261" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.118548 0.0394883 0.001" pos="0.367498 -0.743787 0.794822" quat="0.939655 -0.138009 0.0596933 -0.307309" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0434737 0.015 0.001" pos="0.298197 -0.603441 0.766261" quat="0.745542 0.293846 0.130662 0.583737" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.121083 0.05 0.001" pos="-0.225259 -0.346505 0.62205" quat="0.0125906 0.148439 -0.0380969 -0.988107" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0889633 0.0300353 0.001" pos="-0.197511 -0.365806 0.651172" quat="0.136679 0.0542352 0.119433 -0.981893" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0669601 0.0295357 0.001" pos="-0.168774 -0.595387 0.564346" quat="0.138904 0.00536752 0.172005 -0.975239" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.121666 0.0439315 0.001" pos="-0.126907 -0.239249 0.58549" quat="0.567513 -0.0464706 0.287489 0.770142" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.110942 0.0363465 0.001" pos="-0.110213 -0.428291 0.613125" quat="0.388261 0.226344 0.295934 0.842879" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0622401 0.0211092 0.001" pos="0.211314 -0.631014 0.728048" quat="0.913485 0.33871 0.123956 0.188298" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.1079 0.0406728 0.001" pos="0.249059 -0.763294 0.799679" quat="0.621953 -0.190852 -0.18162 -0.737404" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0765948 0.0343512 0.001" pos="-0.157298 -0.530027 0.523329" quat="0.261087 -0.242925 -0.053618 0.932709" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0461064 0.0170443 0.001" pos="0.247444 -0.707322 0.76307" quat="0.527592 -0.322329 -0.060945 -0.783605" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0849076 0.0287045 0.001" pos="-0.183523 -0.381137 0.650282" quat="0.181202 0.0190775 0.0314286 -0.982758" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0513748 0.0205441 0.001" pos="-0.0163307 -0.592104 0.610521" quat="0.868969 0.371015 -0.324004 -0.0475666" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0481457 0.0155497 0.001" pos="-0.0556522 -0.360794 0.698863" quat="0.808471 -0.187799 -0.526656 -0.183683" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0639822 0.0224377 0.001" pos="-0.141473 -0.757122 0.514213" quat="0.126145 0.0381083 -0.522509 -0.842389" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0788788 0.0313022 0.001" pos="-0.157136 -0.281314 0.62131" quat="0.428092 -0.044841 0.470837 0.77009" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.108118 0.0347006 0.001" pos="-0.0714402 -0.219325 0.664033" quat="0.772556 -0.0964402 -0.072668 0.623358" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.11153 0.0466184 0.001" pos="0.249986 -0.613436 0.806252" quat="0.962415 -0.253585 -0.0621913 0.0747256" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0414317 0.015 0.001" pos="0.0409819 -0.663543 0.742662" quat="0.0860216 -0.00709991 0.348675 -0.933261" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.104471 0.0460948 0.001" pos="0.292085 -0.5462 0.805961" quat="0.6772 0.247941 0.00722473 0.692729" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0771507 0.028467 0.001" pos="0.30774 -0.573219 0.756833" quat="0.78205 -0.255762 -0.231058 0.519227" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0592591 0.0220356 0.001" pos="0.267606 -0.684747 0.744964" quat="0.742444 -0.141092 -0.607329 -0.244993" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0884752 0.0388887 0.001" pos="-0.0907901 -0.771567 0.603589" quat="0.30829 -0.531313 -0.144228 -0.775798" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0896311 0.0384753 0.001" pos="0.282124 -0.710564 0.778941" quat="0.669647 -0.311733 -0.491282 -0.461561" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0965759 0.0355261 0.001" pos="0.345946 -0.68921 0.589788" quat="0.910146 -0.0269857 0.412478 -0.0277278" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0581873 0.0181532 0.001" pos="0.23994 -0.704467 0.724948" quat="0.561775 -0.427848 -0.213537 -0.675097" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0504407 0.0185109 0.001" pos="0.304029 -0.714091 0.737051" quat="0.822953 -0.305359 0.177323 -0.445039" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0602465 0.0244939 0.001" pos="0.269923 -0.597959 0.806939" quat="0.536559 0.31099 -0.0522094 0.782729" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.118319 0.0469487 0.001" pos="-0.0457759 -0.439656 0.583954" quat="0.485361 -0.163279 0.0144775 0.85881" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0607868 0.0203378 0.001" pos="0.015273 -0.302752 0.630322" quat="0.82425 0.395419 -0.158258 0.373108" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0613811 0.0275534 0.001" pos="-0.207289 -0.734465 0.431988" quat="0.704147 0.258018 0.128188 -0.648977" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0680148 0.0281722 0.001" pos="-0.141205 -0.628463 0.604169" quat="0.32779 -0.289886 0.141326 -0.888001" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0870316 0.0296658 0.001" pos="0.0165652 -0.306206 0.670241" quat="0.870607 0.0250063 -0.451182 0.194559" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0780672 0.0257862 0.001" pos="-0.158076 -0.627548 0.551313" quat="0.200073 -0.105886 0.279668 -0.93303" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.109445 0.0350094 0.001" pos="0.0248277 -0.672019 0.880608" quat="0.129695 -0.242897 0.153993 -0.948929" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0924526 0.0403375 0.001" pos="-0.17937 -0.600015 0.531054" quat="0.419015 -0.166441 -0.309051 0.837383" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112003 0.0441508 0.001" pos="-0.142366 -0.514063 0.656394" quat="0.0458349 0.290113 0.0738504 0.953037" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0551817 0.0207416 0.001" pos="-0.132365 -0.386931 0.615286" quat="0.140943 0.0768073 -0.174206 -0.971539" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0842256 0.0357629 0.001" pos="0.320135 -0.593801 0.770729" quat="0.913312 0.145674 0.0332818 0.378858" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0868563 0.0359456 0.001" pos="0.0602798 -0.756659 0.783523" quat="0.604047 -0.0384112 0.00862518 -0.795975" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0551263 0.0205057 0.001" pos="-0.146624 -0.558311 0.603364" quat="0.0342847 -0.104382 0.205346 0.972503" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.102473 0.0344556 0.001" pos="0.220899 -0.640472 0.861272" quat="0.15941 0.4382 -0.140486 0.873403" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0489488 0.0164502 0.001" pos="-0.0829015 -0.357307 0.725087" quat="0.726998 -0.299771 -0.477998 -0.391317" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0539938 0.0223681 0.001" pos="-0.103731 -0.522512 0.527131" quat="0.580258 0.012987 0.308703 0.753548" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0805317 0.0325054 0.001" pos="-0.0172977 -0.656943 0.811391" quat="0.0288333 -0.0185858 -0.321079 0.946431" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.114794 0.0396642 0.001" pos="-0.165884 -0.425608 0.734821" quat="0.436664 -0.219056 -0.182262 -0.853299" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.117501 0.0459778 0.001" pos="0.226746 -0.568901 0.794652" quat="0.839407 0.270874 -0.0422779 0.469293" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0494263 0.0169167 0.001" pos="-0.0914165 -0.352534 0.610298" quat="0.0989866 -0.190228 -0.242268 -0.946214" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101506 0.0439809 0.001" pos="0.28586 -0.690422 0.745093" quat="0.967268 0.181533 0.165903 -0.0625624" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0888819 0.0341024 0.001" pos="0.067786 -0.509765 0.588053" quat="0.995686 0.0195555 0.0424417 0.08016" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114765 0.0408532 0.001" pos="0.0160555 -0.661111 0.625622" quat="0.887008 0.231242 -0.25548 -0.307366" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.103136 0.0344442 0.001" pos="-0.152381 -0.501088 0.635152" quat="0.339453 0.23094 0.0556978 0.91013" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0517118 0.017057 0.001" pos="0.245027 -0.733717 0.670351" quat="0.675521 -0.187496 0.118814 -0.703136" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0652506 0.0240793 0.001" pos="-0.091119 -0.632198 0.615141" quat="0.611072 -0.274703 -0.335231 -0.662382" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0941984 0.0414974 0.001" pos="0.0269257 -0.264301 0.552331" quat="0.743794 -0.455461 -0.122631 0.473589" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0681896 0.0226295 0.001" pos="0.0679501 -0.582993 0.85293" quat="0.301166 0.184233 0.0771023 0.932423" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107613 0.0441083 0.001" pos="0.179334 -0.599124 0.864172" quat="0.187124 0.366258 0.285544 0.865623" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0543767 0.0242259 0.001" pos="0.193505 -0.636344 0.793106" quat="0.990089 -0.131206 -0.0499226 -0.00406656" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0591322 0.0193337 0.001" pos="-0.267497 -0.691837 0.520731" quat="0.211795 -0.336669 -0.128231 -0.90849" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.114463 0.0388052 0.001" pos="0.219281 -0.551889 0.840224" quat="0.596431 -0.00824294 -0.350883 0.721861" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.062299 0.0196716 0.001" pos="0.323731 -0.676598 0.754409" quat="0.980883 0.170083 0.022371 -0.0918725" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0629721 0.0199119 0.001" pos="-0.114853 -0.325667 0.579891" quat="0.294413 -0.269901 -0.0341487 0.916138" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.102778 0.0309903 0.001" pos="0.0010507 -0.564766 0.629627" quat="0.901514 -0.0589265 -0.420545 0.0833196" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0815157 0.0356413 0.001" pos="0.0806261 -0.589488 0.676442" quat="0.86347 -0.224784 -0.361295 -0.270845" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0916078 0.03645 0.001" pos="-0.187164 -0.541001 0.528745" quat="0.0774634 -0.240743 -0.325725 0.911013" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0642849 0.0219472 0.001" pos="-0.113613 -0.486873 0.611236" quat="0.534068 0.112973 0.327789 0.771078" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0939319 0.0302717 0.001" pos="0.00342622 -0.588492 0.80958" quat="0.34901 0.105563 0.0674931 0.928705" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0932287 0.0338118 0.001" pos="0.221165 -0.684072 0.818788" quat="0.835097 -0.490126 0.041277 -0.246345" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0753146 0.0276785 0.001" pos="-0.0947777 -0.29441 0.536803" quat="0.307386 -0.282131 0.10502 0.902711" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.111738 0.0341793 0.001" pos="-0.162715 -0.308952 0.571804" quat="0.0806468 -0.0927298 -0.0228386 0.992157" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0893485 0.0382401 0.001" pos="-0.149333 -0.644504 0.616214" quat="0.243145 -0.39222 0.360974 -0.810396" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0480196 0.0214197 0.001" pos="-0.132614 -0.591353 0.574807" quat="0.136328 0.0793953 0.108668 -0.98148" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113288 0.0499315 0.001" pos="0.227001 -0.564394 0.811879" quat="0.589175 -0.011676 -0.522477 0.616242" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.118094 0.0484185 0.001" pos="0.242966 -0.568336 0.816655" quat="0.754214 -0.603716 -0.184919 0.180259" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0444155 0.016696 0.001" pos="0.00810584 -0.312297 0.612042" quat="0.91065 0.145389 -0.19702 0.33281" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0662369 0.027416 0.001" pos="-0.0538054 -0.51637 0.632135" quat="0.721655 0.24536 -0.3262 0.559113" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.076979 0.0243903 0.001" pos="0.344109 -0.604851 0.724083" quat="0.905059 0.264716 0.198576 0.267134" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0700656 0.027332 0.001" pos="0.0142345 -0.296864 0.649062" quat="0.883561 0.173113 -0.315401 0.299791" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0551151 0.0201705 0.001" pos="-0.274457 -0.648843 0.438411" quat="0.176564 -0.227445 0.106885 0.951667" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0849513 0.0279201 0.001" pos="-0.186929 -0.595905 0.560067" quat="0.121016 0.0195201 0.218058 -0.968207" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.110798 0.0473486 0.001" pos="-0.179933 -0.74498 0.525653" quat="0.153155 -0.00549589 -0.573368 -0.804837" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.099699 0.0429171 0.001" pos="0.364676 -0.608011 0.688291" quat="0.932729 0.145845 0.0177002 0.329291" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0511394 0.0163887 0.001" pos="-0.280473 -0.652249 0.475593" quat="0.136845 0.00865924 -0.172301 0.975454" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.119379 0.0378813 0.001" pos="-0.104878 -0.463568 0.62578" quat="0.425058 0.232946 0.15576 0.860698" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.123957 0.047466 0.001" pos="0.0776438 -0.435334 0.629124" quat="0.63896 0.525617 0.335861 0.450171" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.106175 0.0374642 0.001" pos="-0.264129 -0.727748 0.504663" quat="0.497781 -0.113059 0.325746 -0.795815" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0528012 0.0206543 0.001" pos="-0.131776 -0.609869 0.574253" quat="0.276384 0.0412048 0.317909 -0.906006" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0684364 0.0295003 0.001" pos="0.0708556 -0.488474 0.625127" quat="0.872958 0.209287 0.0436865 0.438447" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.109228 0.0350498 0.001" pos="-0.129648 -0.300919 0.522965" quat="0.284106 -0.158656 0.347915 0.879242" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0980188 0.0378394 0.001" pos="0.300037 -0.606223 0.741229" quat="0.862276 0.171123 -0.325605 0.348107" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0937328 0.0317904 0.001" pos="-0.101598 -0.272112 0.580261" quat="0.579498 -0.000782703 0.333694 0.743525" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120985 0.0488729 0.001" pos="-0.20098 -0.530295 0.607498" quat="0.187395 -0.00817817 -0.359097 0.914257" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0534936 0.0226225 0.001" pos="0.297085 -0.607946 0.802087" quat="0.85149 -0.231478 -0.181181 0.434231" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0533057 0.0226604 0.001" pos="-0.241102 -0.563267 0.52789" quat="0.488756 0.1426 0.188119 0.839877" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0650821 0.0285791 0.001" pos="0.0292725 -0.621241 0.627964" quat="0.922741 -0.0475804 -0.0944968 -0.370616" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0673995 0.0205869 0.001" pos="0.342264 -0.671052 0.624072" quat="0.936727 0.0170582 0.339357 0.0841969" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.118476 0.0408937 0.001" pos="-0.0321703 -0.471854 0.678055" quat="0.515222 -0.449413 -0.208823 -0.699262" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0990379 0.0309627 0.001" pos="-0.169825 -0.545912 0.498219" quat="0.24456 -0.126448 0.291118 0.916216" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0848551 0.0261504 0.001" pos="0.00110288 -0.796955 0.555602" quat="0.874801 -0.262245 -0.151437 -0.378177" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0941155 0.0350325 0.001" pos="-0.0632913 -0.499158 0.622053" quat="0.306722 0.00513283 0.121857 0.943952" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0636933 0.0239133 0.001" pos="0.218419 -0.669297 0.793994" quat="0.129473 -0.447753 -0.110223 -0.877841" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.117955 0.0444055 0.001" pos="-0.269143 -0.734133 0.493587" quat="0.465073 0.168824 -0.117382 -0.861061" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101264 0.0443762 0.001" pos="0.332438 -0.75573 0.803105" quat="0.898741 0.0423289 -0.0375924 -0.434811" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0717546 0.0275162 0.001" pos="0.341657 -0.666533 0.627061" quat="0.85379 -0.394532 0.268179 0.208488" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0634216 0.0212009 0.001" pos="0.0773714 -0.577129 0.76827" quat="0.349478 0.332238 0.400539 0.779135" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0845414 0.0337612 0.001" pos="-0.0119307 -0.707192 0.809342" quat="0.22662 -0.0106562 0.177875 -0.957544" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0642136 0.0240158 0.001" pos="-0.02631 -0.319471 0.679909" quat="0.881913 0.085344 -0.325767 0.329882" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0572545 0.024292 0.001" pos="-0.0483057 -0.377579 0.695088" quat="0.77059 -0.235715 -0.514484 -0.293147" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0506129 0.0186645 0.001" pos="-0.070407 -0.47222 0.604201" quat="0.462401 0.108141 0.078205 0.87657" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.116466 0.0377064 0.001" pos="0.134892 -0.678684 0.817692" quat="0.03446 -0.298607 0.0934831 -0.949161" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.110585 0.033902 0.001" pos="0.0484237 -0.543092 0.861865" quat="0.411773 0.0636984 -0.187799 0.889448" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0427188 0.0165092 0.001" pos="0.261014 -0.666389 0.615009" quat="0.879692 0.215491 0.369996 -0.206901" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0602274 0.0195307 0.001" pos="-0.144149 -0.719246 0.476298" quat="0.382973 0.150303 0.433226 -0.801908" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0771316 0.0259093 0.001" pos="-0.248479 -0.664965 0.533575" quat="0.126965 -0.356647 0.0311443 -0.925048" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.065198 0.0237356 0.001" pos="0.174053 -0.763843 0.787707" quat="0.689286 0.0641732 -0.0809812 -0.717084" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0830272 0.0262868 0.001" pos="-0.189868 -0.716938 0.474416" quat="0.262592 0.266825 0.294996 -0.879106" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0801759 0.0331614 0.001" pos="-0.155536 -0.766295 0.537166" quat="0.0245836 -0.182583 0.528488 -0.82871" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0476054 0.015 0.001" pos="-0.077382 -0.483355 0.610358" quat="0.387279 -0.087253 -0.471394 0.787521" material="leaf"/>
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
    <body name="avocado" pos="0.0180342 -0.373194 0.608136" quat="0.99107 -0.0761042 0.109491 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184325 0.0184325 0.0225887" pos="0 0 -0.00720623" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0127072 0.0127072 0.0203183" pos="0 0 0.00947668" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027795 -0.00166148 0.0010058 0.0571039" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00166148 0.0010058 0.0571039 -0.00664591 0.0040232 0.0864127" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00664591 0.0040232 0.0864127 -0.0149533 0.00905219 0.115722" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0102973 -0.0918534 0.612405" xyaxes="-0.99981 0.0195137 0 -0.00133667 -0.0684859 0.997651" fovy="69.4"/>
  </worldbody>
</mujoco>
