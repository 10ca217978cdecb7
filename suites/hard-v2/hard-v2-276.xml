<mujoco model="hard-v2-276">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.283585" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.283585 0.0925166 -0.505939 0.428725" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0925166 -0.505939 0.428725 0.192042 -0.502964 0.48189" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.192042 -0.502964 0.48189 0.24676 -0.49372 0.549485" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.192042 -0.502964 0.48189 0.245782 -0.446156 0.520996" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0925166 -0.505939 0.428725 0.178172 -0.455393 0.486019" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.178172 -0.455393 0.486019 0.210165 -0.415183 0.547734" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.178172 -0.455393 0.486019 0.205818 -0.393337 0.537346" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.178172 -0.455393 0.486019 0.222292 -0.418075 0.548349" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0925166 -0.505939 0.428725 0.153119 -0.433332 0.516094" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.153119 -0.433332 0.516094 0.199446 -0.357766 0.528352" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.153119 -0.433332 0.516094 0.219309 -0.385068 0.53309" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.153119 -0.433332 0.516094 0.238803 -0.399287 0.557014" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.283585 0.041284 -0.439085 0.434767" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.041284 -0.439085 0.434767 0.115714 -0.413992 0.522857" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.115714 -0.413992 0.522857 0.149158 -0.409385 0.603157" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.115714 -0.413992 0.522857 0.12163 -0.370355 0.604174" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.041284 -0.439085 0.434767 0.0886775 -0.332837 0.487105" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0886775 -0.332837 0.487105 0.0872548 -0.281406 0.504584" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0886775 -0.332837 0.487105 0.118928 -0.285105 0.494751" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0886775 -0.332837 0.487105 0.132793 -0.287134 0.490304" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.041284 -0.439085 0.434767 0.106525 -0.353429 0.488852" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.106525 -0.353429 0.488852 0.128181 -0.30962 0.553183" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.106525 -0.353429 0.488852 0.147047 -0.321461 0.540735" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.283585 -0.0568072 -0.494219 0.449261" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0568072 -0.494219 0.449261 -0.160454 -0.507145 0.518691" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.160454 -0.507145 0.518691 -0.202084 -0.464109 0.580011" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.160454 -0.507145 0.518691 -0.247491 -0.500133 0.5416" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.160454 -0.507145 0.518691 -0.237257 -0.518756 0.537544" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0568072 -0.494219 0.449261 -0.126135 -0.424843 0.517712" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.126135 -0.424843 0.517712 -0.132528 -0.344589 0.565272" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.126135 -0.424843 0.517712 -0.190382 -0.37945 0.53078" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0568072 -0.494219 0.449261 -0.0682278 -0.408139 0.538129" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0682278 -0.408139 0.538129 -0.0829259 -0.370859 0.615655" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0682278 -0.408139 0.538129 -0.124083 -0.34546 0.580989" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.283585 -0.080926 -0.627612 0.512603" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.080926 -0.627612 0.512603 -0.163435 -0.73975 0.621332" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.163435 -0.73975 0.621332 -0.210324 -0.759576 0.726916" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.163435 -0.73975 0.621332 -0.222936 -0.857165 0.664025" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.163435 -0.73975 0.621332 -0.241993 -0.773179 0.722696" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.080926 -0.627612 0.512603 -0.149516 -0.745233 0.6284" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.149516 -0.745233 0.6284 -0.174889 -0.780371 0.746477" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.149516 -0.745233 0.6284 -0.147613 -0.842706 0.708598" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.149516 -0.745233 0.6284 -0.169492 -0.857263 0.690636" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.283585 0.0609806 -0.640527 0.486631" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.0609806 -0.640527 0.486631 0.18768 -0.632018 0.641187" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.18768 -0.632018 0.641187 0.233994 -0.676748 0.774426" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.18768 -0.632018 0.641187 0.226237 -0.59083 0.789969" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.18768 -0.632018 0.641187 0.288173 -0.673007 0.718981" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00848528" fromto="0.0609806 -0.640527 0.486631 0.186593 -0.704601 0.554411" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.006" fromto="0.186593 -0.704601 0.554411 0.294889 -0.752688 0.569049" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="0.186593 -0.704601 0.554411 0.28229 -0.71132 0.579274" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.003" fromto="0.194862 -0.624345 0.668902 0.0613235 -0.378864 0.635552" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0761999 0.0289205 0.001" pos="-0.113569 -0.890442 0.643846" quat="0.820408 0.126781 0.225536 -0.509893" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.11579 0.05 0.001" pos="-0.342939 -0.87477 0.615083" quat="-0.00232263 0.203057 -0.341933 -0.917521" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.122753 0.0375832 0.001" pos="-0.0769006 -0.216413 0.571156" quat="0.795102 -0.197662 -0.0956497 0.565327" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.057398 0.0209086 0.001" pos="-0.265467 -0.804497 0.713392" quat="0.343707 0.0322402 0.185459 -0.920017" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0469965 0.0195679 0.001" pos="0.136067 -0.251848 0.439472" quat="0.489655 -0.535799 0.0911209 0.681803" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.072014 0.0257832 0.001" pos="0.19773 -0.337196 0.602242" quat="0.876616 0.103203 0.0608632 0.466035" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.122508 0.045064 0.001" pos="-0.267694 -0.845921 0.774869" quat="0.32801 -0.415968 -0.413553 -0.740509" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0536623 0.0225113 0.001" pos="-0.266178 -0.727261 0.710944" quat="0.222595 -0.0194849 -0.00124868 0.974716" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.113857 0.0441038 0.001" pos="-0.0853549 -0.473259 0.684095" quat="0.688734 -0.0206114 -0.490587 -0.533427" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0717978 0.0222476 0.001" pos="0.31602 -0.662574 0.760446" quat="0.997662 -0.0330366 0.0098146 0.05902" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0607115 0.0251778 0.001" pos="0.0818402 -0.364347 0.584087" quat="0.296521 0.357594 0.173459 0.868397" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.114491 0.0473392 0.001" pos="0.28481 -0.698673 0.811706" quat="0.736968 0.458603 -0.420761 -0.263669" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0970242 0.0314865 0.001" pos="0.288144 -0.389762 0.544045" quat="0.812706 0.155625 0.134278 0.545215" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.083155 0.0309826 0.001" pos="-0.246157 -0.580781 0.565176" quat="0.474975 -0.155777 -0.113628 -0.858616" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0928869 0.0354835 0.001" pos="0.0883704 -0.215513 0.55956" quat="0.574736 0.251691 -0.209722 0.749898" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.105237 0.0397074 0.001" pos="0.0128366 -0.414374 0.606378" quat="0.107972 -0.229227 -0.183439 -0.949814" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123574 0.05 0.001" pos="-0.0328182 -0.824898 0.764588" quat="0.770996 -0.567032 -0.216454 -0.19284" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.1211 0.05 0.001" pos="-0.309557 -0.815248 0.579667" quat="0.162504 0.185013 0.338117 -0.908317" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.11841 0.0454265 0.001" pos="0.188866 -0.4152 0.635007" quat="0.467996 0.299904 -0.244141 0.794627" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.121275 0.0375247 0.001" pos="0.341348 -0.415486 0.468736" quat="0.933519 0.0691779 0.340376 -0.0888895" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0800198 0.0284396 0.001" pos="0.297468 -0.764766 0.705171" quat="0.709044 -0.26107 0.294012 -0.585369" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114889 0.0435989 0.001" pos="0.0546279 -0.181241 0.468689" quat="0.325222 -0.412606 -0.541983 0.655928" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118491 0.05 0.001" pos="-0.107494 -0.890736 0.659259" quat="0.821006 -0.349157 0.0906989 -0.442506" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0916473 0.0398709 0.001" pos="-0.173374 -0.879331 0.716096" quat="0.679339 0.142297 -0.112919 -0.710985" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0582415 0.0239792 0.001" pos="0.0813077 -0.406845 0.652901" quat="0.422211 -0.216272 -0.394702 -0.786877" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.092099 0.0294978 0.001" pos="0.298674 -0.466426 0.573575" quat="0.960295 0.0310455 -0.153037 -0.231192" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0478654 0.0156402 0.001" pos="0.218357 -0.416853 0.473775" quat="0.684831 -0.10699 0.230749 0.682873" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0806643 0.0277577 0.001" pos="-0.167298 -0.335284 0.596998" quat="0.216283 0.0475864 0.402918 0.88804" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0479348 0.0158267 0.001" pos="0.158151 -0.357223 0.549697" quat="0.228787 0.288396 0.468282 0.803241" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.122403 0.0428017 0.001" pos="-0.167005 -0.346919 0.532034" quat="0.711771 -0.249053 -0.103753 0.648529" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0910912 0.0393778 0.001" pos="0.171227 -0.333959 0.526186" quat="0.586535 0.106083 0.0912763 0.797741" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.122606 0.0379907 0.001" pos="-0.105393 -0.297383 0.444162" quat="0.513413 -0.564516 -0.0840337 0.640834" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0675328 0.0268993 0.001" pos="-0.186812 -0.706691 0.732631" quat="0.618314 0.433524 -0.213876 0.619679" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0531767 0.017554 0.001" pos="0.278372 -0.373409 0.507896" quat="0.881896 0.111618 0.428842 0.160924" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10504 0.0450475 0.001" pos="0.167866 -0.213754 0.49662" quat="0.76746 -0.117464 0.117847 0.619128" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113529 0.040576 0.001" pos="0.33689 -0.454283 0.498453" quat="0.927703 -0.194447 0.271769 -0.166428" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.113906 0.043863 0.001" pos="0.239823 -0.849476 0.546986" quat="0.73799 0.100294 -0.0238064 -0.666892" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0919707 0.0314168 0.001" pos="-0.218649 -0.68212 0.726366" quat="0.471025 0.101611 -0.243949 0.841606" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112181 0.0490803 0.001" pos="-0.322382 -0.582722 0.4804" quat="0.422991 0.16325 0.237216 -0.85916" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0698315 0.0240495 0.001" pos="0.195461 -0.410536 0.590843" quat="0.974465 0.069361 -0.196569 -0.0834757" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0946372 0.0420326 0.001" pos="-0.140747 -0.850213 0.569641" quat="0.746386 -0.0379102 0.460713 -0.478764" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0728706 0.0222374 0.001" pos="0.240797 -0.409997 0.635045" quat="0.768409 0.117733 -0.625708 0.0646262" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.109724 0.0440622 0.001" pos="-0.320274 -0.587492 0.490344" quat="0.328543 0.316678 -0.208409 -0.865066" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0853029 0.0298411 0.001" pos="-0.240453 -0.872552 0.723902" quat="0.156244 -0.114641 0.130095 -0.972379" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.105833 0.0434056 0.001" pos="-0.0463707 -0.332486 0.640376" quat="0.914126 -0.13011 -0.380018 0.0550528" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.120432 0.048477 0.001" pos="0.17603 -0.788779 0.734869" quat="0.578738 0.12287 -0.230011 -0.772697" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.102537 0.0354317 0.001" pos="-0.128348 -0.901338 0.649234" quat="0.666778 0.589526 -0.315374 -0.329251" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0869046 0.0300061 0.001" pos="-0.272429 -0.527024 0.604678" quat="0.279115 -0.199825 0.0427787 -0.938261" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0639199 0.0260008 0.001" pos="0.175719 -0.385942 0.603365" quat="0.416668 0.176988 -0.532852 0.714935" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0641035 0.0252094 0.001" pos="-0.165569 -0.306794 0.525842" quat="0.310541 -0.37595 0.0688257 0.870338" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0590976 0.0238356 0.001" pos="-0.179569 -0.374225 0.552063" quat="0.0296689 0.133221 -0.349619 -0.926897" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0534676 0.0235217 0.001" pos="0.280469 -0.630585 0.789923" quat="0.633291 0.670037 0.150584 0.356814" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0870126 0.0293927 0.001" pos="0.107004 -0.188505 0.486596" quat="0.512739 0.332716 0.455459 0.647268" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0636984 0.0205016 0.001" pos="-0.279491 -0.552064 0.586828" quat="0.209153 -0.470085 0.347638 -0.783852" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0705598 0.0282137 0.001" pos="-0.151357 -0.410701 0.644169" quat="0.267985 -0.151951 -0.196203 -0.930913" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0603898 0.0269663 0.001" pos="0.176298 -0.540983 0.744428" quat="0.516803 -0.00632232 -0.160052 0.840987" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.108322 0.0361778 0.001" pos="0.314354 -0.533485 0.728744" quat="0.912907 -0.270535 -0.0267967 0.304457" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.109792 0.0387261 0.001" pos="0.14468 -0.330929 0.429503" quat="0.506647 -0.408046 0.100992 0.752734" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0849496 0.0373484 0.001" pos="0.302406 -0.399162 0.51726" quat="0.791542 0.589069 0.162662 -0.000582086" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0539153 0.0184758 0.001" pos="-0.255272 -0.81427 0.690558" quat="-0.195147 -0.25971 0.578518 -0.748188" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0552742 0.0238466 0.001" pos="-0.283791 -0.772278 0.66615" quat="0.0437866 0.209105 -0.0849832 -0.973209" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.11964 0.0436209 0.001" pos="0.400325 -0.672411 0.571165" quat="0.941003 -0.143094 -0.0562589 0.301451" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0992446 0.0345197 0.001" pos="0.322944 -0.433203 0.544904" quat="0.97415 0.21123 -0.00462318 -0.0799555" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0809446 0.0279775 0.001" pos="0.18696 -0.296824 0.543011" quat="0.922959 -0.260997 -0.280875 -0.0337271" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0645537 0.0202406 0.001" pos="0.256501 -0.723937 0.703375" quat="0.868308 0.095556 0.0581138 -0.483253" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.123439 0.0461031 0.001" pos="0.266684 -0.584708 0.801548" quat="0.578608 0.498792 -0.203007 0.612542" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0417622 0.015 0.001" pos="0.246688 -0.546171 0.513539" quat="0.80071 -0.369314 0.169336 -0.440223" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0796596 0.0274976 0.001" pos="-0.166854 -0.864165 0.706424" quat="0.693246 -0.143871 0.171133 -0.685146" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0413921 0.0169779 0.001" pos="0.305195 -0.802383 0.593631" quat="0.532563 -0.554762 0.217061 -0.601249" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0857657 0.0336376 0.001" pos="0.169096 -0.233079 0.50122" quat="0.723522 -0.31889 -0.0264877 0.611656" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0906853 0.0334318 0.001" pos="0.115264 -0.220328 0.411325" quat="0.686893 -0.104112 0.495595 0.521272" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106275 0.0468147 0.001" pos="0.153409 -0.684529 0.803477" quat="0.438482 -0.269666 -0.186553 -0.836787" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104274 0.0453625 0.001" pos="0.326062 -0.788001 0.663905" quat="0.823214 -0.200573 -0.417305 -0.328551" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0922073 0.0345222 0.001" pos="-0.180018 -0.856276 0.696139" quat="0.727686 0.119543 -0.209995 -0.641938" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0790658 0.0263958 0.001" pos="-0.248416 -0.84456 0.717844" quat="0.535543 0.0795766 -0.0530747 -0.839074" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0721031 0.03059 0.001" pos="0.252009 -0.796151 0.607445" quat="0.687683 -0.369476 -0.0559628 -0.622453" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0690888 0.0233564 0.001" pos="0.247384 -0.345629 0.464335" quat="0.807488 -0.122082 0.452053 0.358759" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0642595 0.0215798 0.001" pos="-0.30023 -0.754235 0.676852" quat="0.0221523 -0.179371 -0.314009 0.932059" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0828907 0.0284879 0.001" pos="-0.252577 -0.462198 0.595729" quat="0.434276 0.236601 -0.351376 0.794959" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.084723 0.0270842 0.001" pos="0.144791 -0.722302 0.737649" quat="0.357446 -0.208193 0.0908435 -0.905889" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110009 0.0346175 0.001" pos="-0.177231 -0.871493 0.655683" quat="0.713679 0.0685284 -0.133086 -0.68429" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.105036 0.0422278 0.001" pos="0.320568 -0.485331 0.605316" quat="0.895948 -0.11185 -0.367126 -0.223573" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0764491 0.0294935 0.001" pos="-0.213286 -0.923277 0.601583" quat="0.743481 0.000385104 0.458949 -0.486418" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0436138 0.0195469 0.001" pos="0.200257 -0.546219 0.534075" quat="0.522662 -0.437511 0.010043 -0.731648" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.056489 0.0220434 0.001" pos="0.162896 -0.404908 0.600371" quat="-0.00806325 0.411495 0.1921 0.890901" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0554901 0.0218189 0.001" pos="0.221832 -0.333576 0.581163" quat="0.719438 -0.0176036 -0.486104 0.495784" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0765572 0.0325602 0.001" pos="0.0764891 -0.282317 0.581775" quat="0.551893 0.363861 -0.474895 0.580942" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0725349 0.0253259 0.001" pos="-0.205328 -0.519047 0.640452" quat="0.640858 -0.13935 -0.542626 -0.524823" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0404891 0.0164987 0.001" pos="-0.174155 -0.81717 0.741968" quat="0.217517 0.465542 -0.243107 0.822712" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0637178 0.0235201 0.001" pos="0.314345 -0.705924 0.511941" quat="0.843027 -0.285846 0.420353 0.175789" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0991798 0.036405 0.001" pos="0.184733 -0.30624 0.474523" quat="0.558242 -0.423366 -0.137082 0.700239" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.056321 0.0253082 0.001" pos="0.2726 -0.684969 0.785964" quat="0.152938 -0.620294 -0.0427938 -0.768123" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0411953 0.015 0.001" pos="0.267607 -0.786845 0.539779" quat="0.717431 0.241503 0.0854442 -0.647818" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116871 0.0480555 0.001" pos="0.160484 -0.232733 0.373413" quat="0.773515 0.081674 0.594503 0.203888" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0578235 0.0220906 0.001" pos="-0.103866 -0.856432 0.650463" quat="0.838064 0.320834 0.0612698 -0.436989" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0557581 0.0249921 0.001" pos="0.318872 -0.652049 0.59174" quat="0.782181 0.38301 0.120649 0.476383" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0967465 0.0339972 0.001" pos="-0.151117 -0.483269 0.671063" quat="0.791964 0.257425 -0.541982 0.113048" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.109704 0.0401051 0.001" pos="0.119026 -0.565094 0.847878" quat="0.0352481 0.26356 0.270064 0.925397" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0435039 0.0185687 0.001" pos="0.297872 -0.64348 0.768546" quat="0.731848 0.217457 -0.437719 0.474882" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117453 0.0408669 0.001" pos="0.142731 -0.231673 0.379252" quat="0.741514 -0.238743 0.437607 0.449064" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0615413 0.0250979 0.001" pos="0.0937044 -0.228027 0.533864" quat="0.444294 0.394548 0.120921 0.795181" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.057918 0.0189084 0.001" pos="0.27782 -0.635441 0.746498" quat="0.880062 0.419914 -0.160271 -0.153219" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.106811 0.0375637 0.001" pos="0.144582 -0.744479 0.821922" quat="0.329517 -0.156224 -0.156478 -0.917893" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.104355 0.0354142 0.001" pos="-0.138939 -0.363042 0.673044" quat="-0.219613 0.646947 0.238463 0.690192" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0639251 0.0227643 0.001" pos="-0.246751 -0.899845 0.602054" quat="0.467834 0.360919 0.24657 -0.768162" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.120148 0.0468796 0.001" pos="0.370003 -0.676402 0.621653" quat="0.940829 -0.0679938 -0.239544 0.229861" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0676439 0.0269776 0.001" pos="0.263256 -0.329248 0.520592" quat="0.759833 -0.265699 0.0846528 0.587274" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0459677 0.0202249 0.001" pos="0.221309 -0.401888 0.555032" quat="0.491131 0.241019 -0.165687 0.820517" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119513 0.0459945 0.001" pos="-0.302925 -0.605326 0.590745" quat="0.443027 -0.233255 0.0176177 -0.865453" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0860879 0.026297 0.001" pos="0.313389 -0.570897 0.747238" quat="0.974581 -0.163381 0.0113647 0.152867" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0767091 0.0268837 0.001" pos="-0.204512 -0.849552 0.686331" quat="0.710699 0.0926761 -0.155838 -0.67973" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.120898 0.05 0.001" pos="0.344883 -0.461159 0.440425" quat="0.966741 0.0300321 0.253681 0.0125176" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0675451 0.0247408 0.001" pos="0.275111 -0.438559 0.619888" quat="0.802772 -0.274756 -0.333879 -0.410599" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.124148 0.04776 0.001" pos="-0.0492811 -0.902971 0.683064" quat="0.952461 0.0610382 -0.0590305 -0.292587" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.115226 0.0404538 0.001" pos="-0.224886 -0.317777 0.503328" quat="0.0714072 -0.328437 -0.120534 0.934078" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.110807 0.0490816 0.001" pos="-0.089859 -0.283014 0.472282" quat="0.810613 -0.0491779 0.334511 0.478111" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0600922 0.0197046 0.001" pos="0.30653 -0.686941 0.563063" quat="0.943468 -0.125449 -0.045144 0.303467" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.103359 0.0388621 0.001" pos="-0.192035 -0.941017 0.6101" quat="0.603465 0.201487 0.331102 -0.696853" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0404255 0.015 0.001" pos="-0.0427035 -0.391856 0.643728" quat="0.882223 -0.26789 -0.283235 -0.264" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.108572 0.0371628 0.001" pos="0.31915 -0.524067 0.548293" quat="0.944682 -0.163282 -0.171889 -0.226647" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0483331 0.0181229 0.001" pos="0.22962 -0.706737 0.656699" quat="0.671341 -0.362052 0.38522 -0.519447" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.05249 0.0173281 0.001" pos="0.166278 -0.471808 0.595049" quat="0.803081 -0.210964 0.0337262 -0.556253" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0723149 0.0286059 0.001" pos="0.295303 -0.63244 0.710979" quat="0.97502 -0.181484 -0.0409693 0.121328" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.108028 0.0483572 0.001" pos="0.253385 -0.291106 0.486822" quat="0.965245 -0.0217459 0.224005 0.132858" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0808507 0.0313727 0.001" pos="-0.126323 -0.928328 0.642955" quat="0.822759 0.219677 0.169893 -0.495929" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0587927 0.0237425 0.001" pos="0.226136 -0.435054 0.583557" quat="0.417773 0.510279 -0.282099 0.696779" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.112731 0.0387606 0.001" pos="-0.2836 -0.397977 0.445443" quat="0.0707432 0.360689 -0.0187022 -0.929811" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0877148 0.0381275 0.001" pos="-0.0890306 -0.886021 0.738613" quat="0.8993 -0.272612 -0.207046 -0.272167" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0687739 0.0300282 0.001" pos="-0.102886 -0.302793 0.504445" quat="0.802 0.155219 0.436432 0.377135" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0968178 0.0410263 0.001" pos="-0.26778 -0.724792 0.774501" quat="0.240081 0.164288 0.12696 0.948289" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.114411 0.05 0.001" pos="0.287795 -0.370988 0.549017" quat="0.796519 -0.155249 -0.109604 0.57397" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0648899 0.0238632 0.001" pos="0.0902019 -0.237539 0.440349" quat="0.393987 -0.601765 -0.0695941 0.691238" material="leaf"/>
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
    <body name="avocado" pos="0.0265463 -0.373114 0.529838" quat="0.996301 0.0452203 0.0730647 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0203918 0.0203918 0.0266354" pos="0 0 -0.00298908" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0177494 0.0177494 0.0256936" pos="0 0 0.00393085" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276245 0.00210857 0.00044769 0.0549944" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00210857 0.00044769 0.0549944 0.00843426 0.00179076 0.0823644" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00843426 0.00179076 0.0823644 0.0189771 0.00402921 0.109734" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0683252 0.0216777 0.486047" xyaxes="-0.98846 0.151482 0 0.0214855 0.140199 0.98989" fovy="69.4"/>
  </worldbody>
</mujoco>
