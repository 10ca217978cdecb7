<mujoco model="hard-v2-062">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279322" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279322 0.00725144 -0.625052 0.473797" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00725144 -0.625052 0.473797 -0.0106105 -0.74103 0.593277" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0106105 -0.74103 0.593277 -0.0443757 -0.781802 0.679702" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0106105 -0.74103 0.593277 0.00158618 -0.840703 0.659752" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.00725144 -0.625052 0.473797 -0.0539402 -0.706468 0.627249" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0539402 -0.706468 0.627249 -0.128729 -0.764091 0.69685" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0539402 -0.706468 0.627249 -0.112136 -0.70092 0.742305" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0539402 -0.706468 0.627249 -0.0652214 -0.736704 0.768429" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.279322 0.106694 -0.581919 0.529205" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.106694 -0.581919 0.529205 0.108817 -0.670612 0.704696" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.108817 -0.670612 0.704696 0.167665 -0.729131 0.828535" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.108817 -0.670612 0.704696 0.170565 -0.743415 0.825925" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.106694 -0.581919 0.529205 0.26263 -0.679232 0.645747" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.26263 -0.679232 0.645747 0.403367 -0.736349 0.695689" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.26263 -0.679232 0.645747 0.365513 -0.786466 0.683116" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.26263 -0.679232 0.645747 0.394568 -0.693759 0.701912" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.279322 0.00315077 -0.439254 0.435546" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.00315077 -0.439254 0.435546 0.0592373 -0.359907 0.522685" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0592373 -0.359907 0.522685 0.122301 -0.312608 0.55552" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.0592373 -0.359907 0.522685 0.0557439 -0.288853 0.597169" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.00315077 -0.439254 0.435546 0.029999 -0.3718 0.506791" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.029999 -0.3718 0.506791 0.0682852 -0.314455 0.526255" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.029999 -0.3718 0.506791 0.0141096 -0.310626 0.551255" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.029999 -0.3718 0.506791 0.0650448 -0.338593 0.556854" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.279322 -0.132642 -0.564853 0.554008" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.132642 -0.564853 0.554008 -0.18099 -0.579618 0.793926" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.18099 -0.579618 0.793926 -0.171214 -0.589168 0.919734" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.18099 -0.579618 0.793926 -0.257009 -0.560246 0.889382" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.132642 -0.564853 0.554008 -0.17442 -0.611967 0.755306" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.17442 -0.611967 0.755306 -0.258949 -0.625936 0.863713" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.17442 -0.611967 0.755306 -0.16727 -0.664942 0.883342" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.17442 -0.611967 0.755306 -0.268421 -0.633136 0.848973" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.132642 -0.564853 0.554008 -0.279188 -0.634706 0.673114" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.279188 -0.634706 0.673114 -0.42527 -0.647798 0.736488" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.279188 -0.634706 0.673114 -0.347118 -0.663942 0.800721" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.279188 -0.634706 0.673114 -0.408409 -0.646596 0.722432" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.18099 -0.579618 0.793926 -0.0184021 -0.336728 0.682927" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0905218 0.0278339 0.001" pos="-0.218429 -0.665514 0.868204" quat="0.636541 0.0816515 -0.455958 -0.616645" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0498085 0.015 0.001" pos="0.0309212 -0.297847 0.561101" quat="0.53931 0.24342 -0.289299 0.752461" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0797267 0.0338254 0.001" pos="0.165634 -0.648616 0.837975" quat="0.651102 0.44939 -0.145759 0.594029" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.115824 0.0360728 0.001" pos="-0.482834 -0.546706 0.686948" quat="0.444478 -0.0767741 0.142543 0.881037" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122887 0.0458376 0.001" pos="-0.262497 -0.508999 0.936692" quat="0.679729 0.158436 -0.231349 0.67775" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0479108 0.0159667 0.001" pos="0.151693 -0.327109 0.609219" quat="0.853908 -0.0666625 -0.486304 -0.172934" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.080702 0.0359531 0.001" pos="-0.347423 -0.658877 0.801488" quat="0.199185 0.218113 0.230185 -0.927236" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0693248 0.0237256 0.001" pos="-0.207532 -0.746405 0.672602" quat="0.120343 -0.135124 0.095673 0.978829" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104678 0.0327107 0.001" pos="-0.183846 -0.606188 0.733202" quat="0.440079 0.0526519 0.173822 0.8794" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.117753 0.0432058 0.001" pos="-0.476455 -0.654135 0.772453" quat="0.0295895 -0.1095 -0.0695258 0.991111" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.110658 0.0339761 0.001" pos="0.171079 -0.301548 0.615979" quat="0.976238 0.00381906 -0.204583 0.071346" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.108357 0.0386495 0.001" pos="-0.2202 -0.690628 0.701885" quat="0.222212 0.166218 0.356662 0.892068" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0958964 0.0393573 0.001" pos="-0.0728787 -0.268167 0.503717" quat="0.290439 -0.114144 0.280976 0.907562" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0431591 0.015 0.001" pos="-0.0663168 -0.705543 0.773144" quat="0.730059 -0.560037 -0.285938 -0.267604" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0490162 0.0164591 0.001" pos="-0.0729161 -0.781215 0.685834" quat="0.621687 -0.0365718 0.0355181 -0.781605" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.11432 0.0435642 0.001" pos="0.384758 -0.729771 0.573368" quat="0.898862 0.0619307 0.371912 -0.223366" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119723 0.0378263 0.001" pos="-0.351543 -0.70015 0.807175" quat="0.26983 0.218536 -0.143082 -0.926802" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0708599 0.0231814 0.001" pos="0.411388 -0.696645 0.786059" quat="0.505199 -0.585424 -0.397562 -0.49396" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0451149 0.0199679 0.001" pos="-0.292373 -0.54192 0.8463" quat="0.15927 -0.236476 -0.140193 0.948187" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0965408 0.0312505 0.001" pos="0.0264725 -0.23542 0.558068" quat="0.56143 0.149673 0.175428 0.794745" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0481076 0.0191176 0.001" pos="-0.298524 -0.599206 0.825025" quat="0.203413 -0.14357 0.0392141 0.967715" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0828255 0.0311311 0.001" pos="-0.299009 -0.741323 0.825415" quat="0.697737 -0.473163 0.0846191 -0.531149" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0495869 0.0174259 0.001" pos="0.168995 -0.707341 0.879476" quat="0.605612 0.347973 -0.315444 0.642374" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.101723 0.042519 0.001" pos="0.482924 -0.729554 0.61055" quat="0.916906 0.00888969 0.398029 0.0278867" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0870662 0.0363783 0.001" pos="-0.336672 -0.66015 0.783499" quat="0.197105 0.229576 0.157883 -0.939956" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0461257 0.0170168 0.001" pos="0.40489 -0.771293 0.741768" quat="0.710576 -0.228753 -0.376095 -0.548914" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0527135 0.0171149 0.001" pos="-0.102672 -0.637151 0.753776" quat="0.728906 -0.0568675 -0.26126 0.630242" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0989192 0.0390573 0.001" pos="0.045866 -0.227029 0.544081" quat="0.624361 -0.161235 -0.105693 0.756972" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.074393 0.0310899 0.001" pos="-0.263841 -0.637184 0.92908" quat="0.529731 -0.390552 0.0659006 -0.750008" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0588525 0.0264057 0.001" pos="-0.0228213 -0.851999 0.676684" quat="0.780353 0.184043 -0.121989 -0.58506" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0707289 0.0212385 0.001" pos="-0.251172 -0.599476 0.925908" quat="0.647268 0.426201 -0.34426 0.529983" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0730711 0.0236684 0.001" pos="-0.461752 -0.582634 0.693796" quat="0.348125 -0.275627 -0.220596 0.868433" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0465151 0.0207922 0.001" pos="0.0139898 -0.887146 0.621368" quat="0.630744 0.450532 0.0444545 -0.630243" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0591308 0.0248453 0.001" pos="0.417034 -0.738934 0.653826" quat="0.856739 -0.19734 0.383409 -0.282936" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0973507 0.0411966 0.001" pos="-0.191775 -0.765112 0.705302" quat="0.296998 -0.0357177 0.290376 -0.908955" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0528572 0.0223716 0.001" pos="-0.0500277 -0.671043 0.766646" quat="0.760049 0.119224 -0.218948 0.600144" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.084407 0.0264629 0.001" pos="0.433749 -0.784107 0.688348" quat="0.828372 -0.104272 0.14905 -0.529821" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102225 0.0320646 0.001" pos="0.171603 -0.314219 0.456696" quat="0.915914 -0.0561327 0.37774 0.123546" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102413 0.0460341 0.001" pos="-0.194306 -0.501049 0.960954" quat="0.55252 0.644638 -0.0421031 0.526679" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0600261 0.0242135 0.001" pos="0.00285671 -0.278551 0.487534" quat="0.467538 -0.404599 -0.0271184 0.785476" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.116367 0.0401536 0.001" pos="-0.329348 -0.792061 0.82368" quat="0.68304 -0.317949 0.167986 -0.635724" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0500755 0.0175593 0.001" pos="-0.19915 -0.690708 0.797966" quat="0.536586 -0.0364018 0.137846 -0.831714" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0946836 0.038189 0.001" pos="0.0784042 -0.334116 0.690153" quat="0.721878 -0.283929 -0.466575 -0.424953" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.102775 0.044751 0.001" pos="-0.362088 -0.553617 0.815101" quat="0.511002 0.317104 0.0977486 0.792948" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0905104 0.0334529 0.001" pos="0.38833 -0.756107 0.771642" quat="0.729225 -0.245721 -0.342575 -0.538976" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0884922 0.03601 0.001" pos="0.465036 -0.65225 0.638494" quat="0.914966 0.0573137 0.347236 0.197433" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0464543 0.016324 0.001" pos="-0.221569 -0.560756 0.938422" quat="0.280502 0.116282 -0.247426 0.920096" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.117203 0.0420076 0.001" pos="-0.36677 -0.652393 0.798262" quat="0.157656 0.168236 0.24849 -0.940794" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110848 0.0368783 0.001" pos="-0.136134 -0.875678 0.645757" quat="0.616504 0.253005 -0.0166252 -0.745409" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0595409 0.0244693 0.001" pos="-0.396957 -0.716636 0.783522" quat="0.406806 -0.014116 0.313355 -0.857974" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0712739 0.0241732 0.001" pos="-0.283091 -0.632144 0.848767" quat="0.400097 -0.0535673 0.126204 -0.90616" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0947256 0.0325428 0.001" pos="-0.0785807 -0.911714 0.635869" quat="0.331068 0.158391 -0.113017 -0.923327" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0627499 0.0202905 0.001" pos="-0.252444 -0.617802 0.941454" quat="0.505489 -0.523297 0.0461318 -0.68448" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.100802 0.0409068 0.001" pos="0.387768 -0.812434 0.621071" quat="0.727843 0.326097 0.075301 -0.598528" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.119077 0.0496041 0.001" pos="-0.217657 -0.628804 0.820333" quat="0.869328 -0.252729 -0.421464 -0.0525827" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0810617 0.0316531 0.001" pos="0.193402 -0.656087 0.881949" quat="0.750988 -0.288601 -0.518684 0.289298" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0688236 0.0247214 0.001" pos="0.115631 -0.678794 0.861064" quat="0.237485 0.485033 -0.00222837 0.841629" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0787394 0.0330944 0.001" pos="-0.248633 -0.627127 0.893242" quat="0.214278 0.17359 -0.364296 0.889517" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124802 0.0486858 0.001" pos="-0.40336 -0.590084 0.826948" quat="0.362583 0.465928 -0.206816 0.780174" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0796368 0.0267817 0.001" pos="0.259973 -0.70844 0.825835" quat="0.993724 -0.0144137 0.0127581 0.110193" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0860591 0.0355119 0.001" pos="-0.0729021 -0.585604 0.91926" quat="0.991404 -0.100635 -0.0835691 0.00280205" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0526307 0.0165708 0.001" pos="0.3218 -0.820372 0.699697" quat="0.584817 -0.132356 -0.144956 -0.787057" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0522677 0.0209729 0.001" pos="-0.449568 -0.668539 0.673961" quat="0.26302 0.353396 0.191271 -0.877124" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0884398 0.0269352 0.001" pos="0.251075 -0.672933 0.852709" quat="0.926451 0.21183 -0.0561476 0.306047" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0401853 0.0150477 0.001" pos="-0.0925176 -0.771576 0.658615" quat="0.0143751 -0.0322956 -0.0861662 0.995653" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.042603 0.0188128 0.001" pos="-0.412387 -0.595245 0.715523" quat="0.475734 0.106234 0.13585 0.862518" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0562973 0.0184304 0.001" pos="-0.0707141 -0.802249 0.744804" quat="0.631797 0.219831 -0.257437 -0.697304" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.106136 0.0451593 0.001" pos="-0.251673 -0.445937 0.874448" quat="0.604089 0.266719 0.237845 0.712297" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0519971 0.0179542 0.001" pos="0.420678 -0.688495 0.658415" quat="0.940935 -0.0729169 0.175296 0.280349" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0527748 0.0180225 0.001" pos="0.100805 -0.288693 0.494798" quat="0.77714 -0.0801209 0.342435 0.521893" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.113987 0.0405364 0.001" pos="-0.456066 -0.766432 0.72483" quat="0.538823 0.157903 -0.248556 -0.789276" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.114694 0.0475524 0.001" pos="-0.296543 -0.574186 0.91701" quat="0.0799766 0.155481 -0.209687 0.962009" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0791551 0.0313268 0.001" pos="-0.489185 -0.648148 0.667351" quat="0.138399 0.376075 0.312068 -0.86141" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.077988 0.0274845 0.001" pos="-0.306358 -0.561594 0.811958" quat="0.363362 0.126458 0.426765 0.818442" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.114094 0.0429285 0.001" pos="-0.327676 -0.51709 0.873434" quat="0.483397 0.0116735 -0.0567979 0.873479" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0716182 0.0277457 0.001" pos="0.329876 -0.839371 0.724477" quat="0.60209 -0.161847 -0.254809 -0.739165" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0583205 0.0247545 0.001" pos="-0.0777135 -0.804187 0.748684" quat="0.624888 -0.114021 0.127652 -0.761721" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.105971 0.0399876 0.001" pos="0.456028 -0.71342 0.597841" quat="0.821965 0.411745 0.370286 -0.133143" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.060335 0.024049 0.001" pos="-0.351485 -0.71021 0.718679" quat="0.479648 0.00964494 0.174634 -0.859854" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0699848 0.0262891 0.001" pos="0.11923 -0.726348 0.88598" quat="0.0418762 0.477701 0.0544963 0.87583" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0594444 0.0227502 0.001" pos="-0.0555802 -0.695466 0.7862" quat="0.890724 0.235743 -0.362407 0.140348" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0867326 0.0376843 0.001" pos="-0.280616 -0.46129 0.889534" quat="0.619242 -0.0227663 -0.0300369 0.784295" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0894344 0.0360002 0.001" pos="0.0866867 -0.71789 0.882958" quat="-0.126247 0.385779 0.288107 0.867312" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0428184 0.0172091 0.001" pos="-0.0110114 -0.74926 0.777655" quat="0.894181 -0.405355 -0.0799612 -0.172434" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.124344 0.05 0.001" pos="0.408833 -0.809456 0.807206" quat="0.70357 -0.429638 -0.401983 -0.39851" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0821826 0.036476 0.001" pos="0.380287 -0.848607 0.609872" quat="0.7345 0.191113 0.37444 -0.532711" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0647899 0.0256496 0.001" pos="-0.00892644 -0.244005 0.584022" quat="0.298567 0.0748573 0.481651 0.820528" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0467958 0.0204077 0.001" pos="0.0839866 -0.297666 0.583616" quat="0.781738 0.126209 -0.551281 0.262768" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124484 0.0401882 0.001" pos="-0.345804 -0.512189 0.800049" quat="0.181289 -0.230978 -0.105473 0.950084" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0530019 0.0195049 0.001" pos="-0.260521 -0.57879 0.879827" quat="0.677421 0.0122828 -0.470316 0.565467" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112196 0.0482301 0.001" pos="0.11453 -0.323681 0.704454" quat="0.852562 0.0649797 -0.503975 -0.122172" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.121983 0.0407251 0.001" pos="-0.282032 -0.661323 0.942327" quat="-0.0520319 -0.311238 0.906098 -0.281799" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0705379 0.0254782 0.001" pos="0.409182 -0.820266 0.711209" quat="0.677899 -0.272844 0.135471 -0.669071" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.09504 0.031811 0.001" pos="-0.342381 -0.504796 0.8476" quat="0.286294 -0.173559 0.0947803 0.937513" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109335 0.0416982 0.001" pos="-0.107807 -0.581638 0.768627" quat="0.707489 -0.0400608 -0.230037 0.667036" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0635662 0.0223033 0.001" pos="-0.323811 -0.597715 0.87188" quat="0.268426 0.0531214 0.230129 -0.933898" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.058203 0.020201 0.001" pos="0.193117 -0.791948 0.803692" quat="0.825089 0.0725724 0.126559 -0.545843" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0868545 0.0354273 0.001" pos="-0.262041 -0.626477 0.932894" quat="0.24298 -0.0362425 -0.468491 -0.848624" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0641719 0.0212963 0.001" pos="-0.46709 -0.618 0.680844" quat="0.290704 -0.274432 0.267727 0.876642" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101937 0.0309389 0.001" pos="0.150754 -0.292138 0.665262" quat="0.83915 -0.449522 -0.262629 -0.157426" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0435929 0.015 0.001" pos="-0.00966107 -0.741353 0.783355" quat="0.786236 -0.594456 -0.100667 -0.135356" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0783815 0.0325126 0.001" pos="-0.0345526 -0.813887 0.716595" quat="0.7316 -0.32309 0.207558 -0.563288" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0461636 0.0184019 0.001" pos="-0.224989 -0.613965 0.921934" quat="0.190562 -0.183619 0.170067 -0.949235" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.073276 0.0298743 0.001" pos="-0.267599 -0.663359 0.828275" quat="0.913426 0.0719568 -0.400227 -0.0170986" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0432145 0.0151327 0.001" pos="-0.152513 -0.710329 0.850715" quat="0.778689 -0.178422 0.224671 -0.557972" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0400934 0.015 0.001" pos="-0.434494 -0.62608 0.68201" quat="0.0968176 -0.40134 -0.230042 0.881268" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0461843 0.0182372 0.001" pos="0.112356 -0.278438 0.591074" quat="0.978212 -0.0217449 -0.0681202 0.194907" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0622414 0.0229235 0.001" pos="-0.104581 -0.739784 0.66813" quat="0.214887 0.0449429 -0.19076 0.956773" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0677684 0.0300642 0.001" pos="-0.125802 -0.697792 0.732021" quat="0.191904 0.533674 0.178284 0.804102" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0657587 0.0235483 0.001" pos="-0.00877246 -0.879285 0.5937" quat="0.670631 -0.070031 0.512641 -0.531553" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.110149 0.0473717 0.001" pos="0.0333552 -0.213768 0.463419" quat="0.603902 -0.062251 0.334567 0.720758" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0931225 0.0353353 0.001" pos="0.161708 -0.774306 0.693519" quat="0.734822 0.398965 -0.0929951 -0.54057" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0625601 0.0225197 0.001" pos="-0.202204 -0.63309 0.881842" quat="0.794783 -0.200279 -0.53436 -0.20656" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0480559 0.015785 0.001" pos="-0.369081 -0.594768 0.732841" quat="0.461542 0.293753 -0.0718573 0.833981" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.115516 0.05 0.001" pos="-0.216078 -0.458992 0.960844" quat="0.764331 0.269454 -0.15945 0.56371" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0470506 0.0206197 0.001" pos="0.00240679 -0.836653 0.721665" quat="0.60926 0.367988 -0.576265 0.401629" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0819326 0.03326 0.001" pos="-0.252286 -0.630597 0.898399" quat="0.0233097 0.263216 0.358566 0.895324" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.103056 0.0312531 0.001" pos="-0.060602 -0.616072 0.905286" quat="0.944307 0.295224 -0.107516 -0.0978106" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.119367 0.0414643 0.001" pos="-0.264269 -0.669294 0.96755" quat="0.682263 -0.0866234 -0.345258 -0.638601" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0663437 0.0297143 0.001" pos="-0.162297 -0.721175 0.757251" quat="0.26036 0.475267 0.0977515 0.834733" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.102527 0.0424788 0.001" pos="-0.0245442 -0.209605 0.56421" quat="0.35407 -0.18183 -0.073573 0.914417" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.108529 0.0437266 0.001" pos="0.111919 -0.270754 0.610119" quat="0.940677 0.0745496 -0.252582 0.213941" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0908672 0.034198 0.001" pos="-0.104845 -0.648272 0.80803" quat="0.548145 -0.103001 -0.505698 0.658177" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0751463 0.0231337 0.001" pos="-0.217563 -0.613421 0.940518" quat="0.790539 0.019531 -0.515383 -0.330224" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0569098 0.0231532 0.001" pos="0.180237 -0.790069 0.797419" quat="0.7891 0.0839941 0.0973832 -0.600652" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.115619 0.0411683 0.001" pos="-0.477085 -0.675743 0.628008" quat="0.11689 0.399747 -0.0306459 -0.908625" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.109066 0.0355275 0.001" pos="0.198704 -0.845128 0.797336" quat="0.789137 0.0485196 0.12245 -0.599928" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0710563 0.0226464 0.001" pos="-0.401446 -0.696949 0.660272" quat="0.471445 0.0215647 0.524347 -0.708756" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.111604 0.0438046 0.001" pos="-0.449793 -0.584889 0.824941" quat="0.459788 0.353776 -0.296905 0.758476" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0599338 0.0226215 0.001" pos="-0.22166 -0.67281 0.901589" quat="0.821481 -0.106493 -0.348599 -0.438529" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0691873 0.0301852 0.001" pos="0.385868 -0.809684 0.701247" quat="0.730091 -0.0443992 -0.0715017 -0.678146" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0607831 0.0192626 0.001" pos="0.361993 -0.846614 0.637438" quat="0.636244 0.27204 0.172802 -0.700947" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.048431 0.0176031 0.001" pos="-0.244795 -0.567234 0.868773" quat="0.499554 0.454819 0.174109 0.71643" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.116149 0.0394894 0.001" pos="0.0438955 -0.210295 0.540833" quat="0.648085 -0.0148358 0.0749866 0.757722" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0497379 0.0155971 0.001" pos="0.343558 -0.798873 0.624816" quat="0.711887 0.228697 0.330899 -0.575691" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0919072 0.0341445 0.001" pos="-0.0175263 -0.237243 0.547518" quat="0.336153 -0.199528 -0.135539 0.910395" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0669182 0.0261946 0.001" pos="-0.406871 -0.614905 0.784915" quat="0.309496 0.504201 -0.133509 0.795091" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0533921 0.0174191 0.001" pos="0.123803 -0.371441 0.568935" quat="0.950321 0.162664 -0.132322 -0.230047" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0521703 0.0229887 0.001" pos="-0.00183769 -0.744407 0.788325" quat="0.984941 0.0319666 -0.160812 -0.0548508" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0939741 0.02849 0.001" pos="-0.452363 -0.645996 0.629417" quat="-0.153792 0.388584 -0.353436 -0.836919" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.063824 0.0202827 0.001" pos="0.0475737 -0.822366 0.712069" quat="0.804934 -0.394597 -0.406747 -0.175871" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0912929 0.030358 0.001" pos="0.0154745 -0.231898 0.521036" quat="0.497044 -0.237885 0.0239511 0.834137" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0742832 0.0292764 0.001" pos="-0.422106 -0.588446 0.785989" quat="0.440553 0.384923 -0.0986811 0.80499" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0408938 0.015 0.001" pos="-0.381992 -0.64113 0.757857" quat="0.0969512 -0.121294 -0.367999 0.916769" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0660746 0.0288043 0.001" pos="-0.165179 -0.625868 0.86494" quat="0.864749 -0.0274943 -0.495302 -0.0782818" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0938389 0.033723 0.001" pos="-0.459042 -0.724324 0.677313" quat="0.475859 0.106406 0.289462 -0.823679" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.111488 0.0372365 0.001" pos="-0.246824 -0.490082 0.905113" quat="0.468318 -0.00937264 -0.394987 0.790301" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.116509 0.0487078 0.001" pos="-0.0381675 -0.785506 0.76788" quat="0.755645 -0.339502 -0.3588 -0.430118" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.118223 0.03855 0.001" pos="0.0481889 -0.654866 0.718539" quat="0.887366 0.32566 -0.133341 0.297906" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.130805 -0.299117 0.3" quat="0.971373 0 0 -0.237561" material="board"/>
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
    <body name="avocado" pos="-0.0208046 -0.339117 0.589482" quat="0.995309 0.0863951 -0.043532 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191029 0.0191029 0.0249982" pos="0 0 -0.0091655" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0125212 0.0125212 0.0221104" pos="0 0 0.0120533" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0321637 0.00116366 0.00204508 0.0518014" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00116366 0.00204508 0.0518014 0.00465463 0.00818031 0.0714392" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00465463 0.00818031 0.0714392 0.0104729 0.0184057 0.0910769" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0207643 -0.031139 0.5871" xyaxes="-0.985533 0.169485 0 0.00411477 0.0239269 0.999705" fovy="69.4"/>
  </worldbody>
</mujoco>
